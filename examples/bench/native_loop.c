/* A minimal native FMI 2.0 Co-Simulation master (no Python in the loop): loads
 * an extracted FMU's shared library with dlopen, runs the built-in sweep with
 * the given tolerances and communication step, reads the given outputs after
 * every doStep, and prints the wall time and the process CPU time of the
 * stepping loop of each run (one line per run: "wall cpu", in seconds; on a
 * shared machine the CPU time does not count the time the loop waited for a core).
 * compare.py compiles and drives it; it uses only the FMI 2.0 C API.
 *
 *   native_loop LIB GUID STOP STEP RUNS RTOL ATOL OUTFILE|- BOOL_VR|-1 INT_VR|-1 INT_VALUE VR_PARAMS(11) VR_OUT...
 *
 * BOOL_VR: a Boolean parameter set to true before initialization (-1: none).
 * INT_VR, INT_VALUE: an Integer (enumeration) parameter set before initialization
 *            (-1: none), e.g. solver.method.
 *
 * VR_PARAMS: amplitudeX amplitudeY amplitudeTheta fStart fEnd duration rtol atol
 *            platform.x platform.y platform.theta (the last three are also written,
 *            at every communication point of one extra untimed run, as doubles to
 *            OUTFILE unless it is "-").
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef int fmi2Status;
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *message, ...) {
    (void)env;
    if (status >= 2) fprintf(stderr, "[%s] %s: %s\n", name, category, message);
}

#define LOAD(name)                                                   \
    name##_t name = (name##_t)dlsym(lib, #name);                     \
    if (!name) { fprintf(stderr, "missing %s\n", #name); return 2; }

typedef fmi2Component (*fmi2Instantiate_t)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*fmi2SetupExperiment_t)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*fmi2EnterInitializationMode_t)(fmi2Component);
typedef fmi2Status (*fmi2ExitInitializationMode_t)(fmi2Component);
typedef fmi2Status (*fmi2SetReal_t)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
typedef fmi2Status (*fmi2GetReal_t)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*fmi2SetBoolean_t)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Boolean *);
typedef fmi2Status (*fmi2SetInteger_t)(fmi2Component, const fmi2ValueReference *, size_t, const int *);
typedef fmi2Status (*fmi2DoStep_t)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef void (*fmi2FreeInstance_t)(fmi2Component);

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double cpu_now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv) {
    if (argc < 23) {
        fprintf(stderr, "usage: native_loop LIB GUID STOP STEP RUNS RTOL ATOL OUTFILE|- BOOL_VR|-1 INT_VR|-1 INT_VALUE VR_PARAMS(11) VR_OUT...\n");
        return 1;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi2Instantiate) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2SetReal) LOAD(fmi2GetReal) LOAD(fmi2DoStep)
    LOAD(fmi2FreeInstance) LOAD(fmi2SetBoolean) LOAD(fmi2SetInteger)
    const char *guid = argv[2];
    double stop = atof(argv[3]), step = atof(argv[4]);
    int runs = atoi(argv[5]);
    double rtol = atof(argv[6]), atol = atof(argv[7]);
    const char *outfile = argv[8];
    int bool_vr = atoi(argv[9]);
    int int_vr = atoi(argv[10]), int_value = atoi(argv[11]);
    fmi2ValueReference par[11];
    for (int i = 0; i < 11; i++) par[i] = (fmi2ValueReference)atoi(argv[12 + i]);
    size_t nout = (size_t)(argc - 23);
    fmi2ValueReference *out = malloc((nout + 1) * sizeof *out);
    for (size_t i = 0; i < nout; i++) out[i] = (fmi2ValueReference)atoi(argv[23 + i]);
    double *values = malloc((nout + 1) * sizeof *values);
    long steps = (long)(stop / step + 0.5);
    double *pose = strcmp(outfile, "-") ? malloc(3 * sizeof(double) * (size_t)(steps + 1)) : NULL;
    const double sweep[8] = {0.35e-3, 0.225e-3, 0.01, 0.0, 30.0, 60.0, rtol, atol};
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    for (int run = 0; run < runs + (pose ? 1 : 0); run++) { /* an extra, untimed run records the pose */
        fmi2Component c = fmi2Instantiate("native", 1, guid, "", &callbacks, 0, 0);
        if (!c) { fprintf(stderr, "instantiate failed\n"); return 3; }
        fmi2ValueReference bvr = (fmi2ValueReference)bool_vr;
        fmi2Boolean on = 1;
        fmi2ValueReference ivr = (fmi2ValueReference)int_vr;
        if (fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) || fmi2SetReal(c, par, 8, sweep) ||
            (bool_vr >= 0 && fmi2SetBoolean(c, &bvr, 1, &on)) ||
            (int_vr >= 0 && fmi2SetInteger(c, &ivr, 1, &int_value)) ||
            fmi2EnterInitializationMode(c) || fmi2ExitInitializationMode(c)) {
            fprintf(stderr, "initialization failed\n");
            return 3;
        }
        fmi2ValueReference pv[3] = {par[8], par[9], par[10]};
        int record = pose && run == runs;
        if (record) fmi2GetReal(c, pv, 3, pose);
        double started = now(), cpu_started = cpu_now();
        for (long k = 0; k < steps; k++) {
            if (fmi2DoStep(c, k * step, step, 1) != 0) { fprintf(stderr, "doStep failed at %ld\n", k); return 4; }
            if (nout && fmi2GetReal(c, out, nout, values) != 0) { fprintf(stderr, "getReal failed\n"); return 4; }
            if (record) fmi2GetReal(c, pv, 3, pose + 3 * (k + 1));
        }
        double elapsed = now() - started, cpu = cpu_now() - cpu_started;
        if (!record) printf("%.9f %.9f\n", elapsed, cpu);
        fflush(stdout);
        fmi2FreeInstance(c);
    }
    if (pose) {
        FILE *f = fopen(outfile, "wb");
        fwrite(pose, sizeof(double), 3 * (size_t)(steps + 1), f);
        fclose(f);
    }
    return 0;
}
