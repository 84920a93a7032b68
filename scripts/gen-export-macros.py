#!/usr/bin/env python3
# Regenerates the export_fmi2!/export_fmi3! macros at the end of src/fmi/fmi2.rs and
# src/fmi/fmi3.rs from the generic extern "C" functions above them (and the
# function lists of their unused_type_accessors!/unsupported! invocations):
#   python3 scripts/gen-export-macros.py src/fmi/fmi2.rs src/fmi/fmi3.rs && cargo fmt
import re, sys
def split_args(a):
    out=[];depth=0;cur=''
    for ch in a:
        if ch in '(<[': depth+=1
        if ch in ')>]': depth-=1
        if ch==',' and depth==0:
            out.append(cur.strip()); cur=''
        else: cur+=ch
    if cur.strip(): out.append(cur.strip())
    return out
def qualify(t, v):
    t=re.sub(r'\b(Fmi%s\w+)'%v, r'$crate::fmi::fmi%s::\1'%v, t)
    t=re.sub(r'\b(c_char|c_int|c_void)\b', r'::std::ffi::\1', t)
    return t
def sigs(s, v):
    res=[]
    for m in re.finditer(r'pub (unsafe )?extern "C" fn (fmi%s\w+)(<I: FmiInstance>)?\((.*?)\)\s*(->\s*[^{]+?)?\s*\{'%v, s, re.S):
        res.append((m.group(2), bool(m.group(3)), split_args(m.group(4)), (m.group(5) or '').strip(), m.start()))
    # inner macro lists
    if v=='3':
        body=re.search(r'\nunused_type_accessors! \{(.*?)\n\}', s, re.S).group(1)
        for m in re.finditer(r'(fmi3\w+), "\w+", \w+, \((.*?)\);', body):
            args=['c: Fmi3Instance','value_references: *const Fmi3ValueReference','n_value_references: usize']+split_args(m.group(2))
            res.append((m.group(1), True, args, '-> Fmi3Status', 0))
        body=re.search(r'\nunsupported! \{(.*?)\n\}', s, re.S).group(1)
        for m in re.finditer(r'(fmi3\w+)\((.*?)\)\s*=>', body, re.S):
            args=['c: Fmi3Instance']+split_args(m.group(2))
            res.append((m.group(1), True, args, '-> Fmi3Status', 0))
    res=[r for r in res if r[0] != 'fmi%s' % v]
    return res
def macro(path, v):
    s=open(path).read()
    s=s.split('\n// ---- export macro')[0]
    items=[]
    for name, generic, args, ret, _ in sigs(s, v):
        names=[a.split(':')[0].strip() for a in args]
        params=', '.join('%s: %s'%(n, qualify(a.split(':',1)[1].strip(), v)) for n,a in zip(names,args))
        call='$crate::fmi::fmi%s::%s%s(%s)'%(v, name, '::<$instance>' if generic else '', ', '.join(names))
        ret=qualify(ret, v)
        if not generic:
            items.append(f'''        /// `{name}` (the same for every model).
        #[no_mangle]
        pub extern "C" fn {name}() {ret} {{
            {call}
        }}
''')
            continue
        items.append(f'''        /// `{name}` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI {v}.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn {name}({params}) {ret} {{
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {{ {call} }}
        }}
''')
    count=len(items)
    m=f'''
// ---- export macro: generated from the functions above by
// scripts/gen-export-macros.py (rerun it after adding or changing an export;
// the panic-guard test calls every exported symbol)

/// Exports the {count} FMI {v}.0 functions for `$instance` (a type
/// implementing [`FmiInstance`](crate::fmi::FmiInstance)) as unmangled C
/// symbols. Invoke it once, at the top level of a module, in the crate that
/// builds the FMU's cdylib.
#[macro_export]
macro_rules! export_fmi{v} {{
    ($instance:ty) => {{
{''.join(items)}    }};
}}
'''
    open(path,'w').write(s.rstrip('\n')+'\n'+m)
    print(path, count)
macro(sys.argv[1], '2'); macro(sys.argv[2], '3')
