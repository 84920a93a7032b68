//! The one variable table of the FMU. Both `modelDescription.xml` files are
//! generated from it, and the instance reads and writes values through it.
//!
//! The value reference of a variable is its index in [`VARIABLES`], which is
//! also its discriminant in [`Var`]: lookups are O(1) and cannot drift.

use std::f64::consts::PI;

use crate::model::DEFAULT_HINGE_STIFFNESS;

/// Value type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    /// FMI 2.0 Real / FMI 3.0 Float64.
    Real,
    /// FMI 2.0 Integer / FMI 3.0 Int32.
    Integer,
    /// Boolean.
    Boolean,
    /// Enumeration (FMI 2.0 Integer access, FMI 3.0 Int64 access).
    Enumeration(&'static EnumerationType),
}

/// An enumeration type with its items.
#[derive(Debug, PartialEq, Eq)]
pub struct EnumerationType {
    /// Type name as declared in `TypeDefinitions`.
    pub name: &'static str,
    /// What it chooses.
    pub description: &'static str,
    /// `(name, value, description)`.
    pub items: &'static [(&'static str, i64, &'static str)],
}

/// Integration methods.
pub static SOLVER_METHOD: EnumerationType = EnumerationType {
    name: "SolverMethod",
    description: "Integration method inside a communication step",
    items: &[
        (
            "DormandPrince45",
            1,
            "Adaptive embedded Runge-Kutta 5(4) with error control (default)",
        ),
        (
            "RungeKutta4",
            2,
            "Classical fixed-step Runge-Kutta 4, the paper's method",
        ),
        (
            "DormandPrince853",
            3,
            "Adaptive Runge-Kutta 8(5,3) of Hairer (DOP853) with a continuous extension of order 7: far fewer, longer steps at tight tolerances; with interpolateCommunicationPoints the fastest for a smooth excitation",
        ),
    ],
};

/// Where the base velocity comes from.
pub static VELOCITY_SOURCE: EnumerationType = EnumerationType {
    name: "BaseVelocitySource",
    description: "Where the base velocity comes from",
    items: &[
        (
            "FromDisplacement",
            1,
            "Derived from the displacement inputs across communication points (Co-Simulation only)",
        ),
        (
            "FromInputs",
            2,
            "Taken from the velocity inputs base.vx, base.vy, base.omega",
        ),
        (
            "Automatic",
            3,
            "FromDisplacement in Co-Simulation, FromInputs in Model Exchange (default)",
        ),
    ],
};

/// All enumeration types, in declaration order.
pub static ENUMERATION_TYPES: [&EnumerationType; 2] = [&SOLVER_METHOD, &VELOCITY_SOURCE];

/// Causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// The independent variable `time`.
    Independent,
    /// Parameter set by the user.
    Parameter,
    /// Input set by the master.
    Input,
    /// Output computed by the FMU.
    Output,
    /// Internal variable exposed for inspection.
    Local,
}

/// Variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization.
    Fixed,
    /// May be changed between steps.
    Tunable,
    /// Changes only at events (integer outputs; none here but the enum is complete).
    Discrete,
    /// Changes continuously.
    Continuous,
}

/// Which inputs an output depends on directly (at the same communication point).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feedthrough {
    /// None: a function of the FMU's state only.
    None,
    /// The base pose inputs `base.x, base.y, base.theta`.
    BasePose,
    /// All six base inputs.
    BaseMotion,
}

/// One variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    /// Its identity; `id as usize` is its index and value reference.
    pub id: Var,
    /// Structured name (`base.x`, `leg[1].alpha`).
    pub name: &'static str,
    /// One line for the XML and the documentation.
    pub description: &'static str,
    /// Value type.
    pub value_type: ValueType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Start value (parameters and inputs; booleans as 0/1, enumerations as their value).
    pub start: Option<f64>,
    /// Unit name from [`UNITS`].
    pub unit: Option<&'static str>,
    /// Smallest allowed value.
    pub min: Option<f64>,
    /// Largest allowed value.
    pub max: Option<f64>,
    /// For outputs: which inputs it depends on directly.
    pub feedthrough: Feedthrough,
    /// Model Exchange: for a state derivative `der(x)`, the state `x`.
    pub derivative_of: Option<Var>,
    /// Model Exchange: for a continuous state, its nominal magnitude.
    pub nominal: Option<f64>,
}

/// A unit: name and SI base-unit exponents `(kg, m, s, rad)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Unit name as used in the variables.
    pub name: &'static str,
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
}

/// Every unit a variable uses.
pub static UNITS: [Unit; 16] = [
    Unit {
        name: "s",
        kg: 0,
        m: 0,
        s: 1,
        rad: 0,
    },
    Unit {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        rad: 0,
    },
    Unit {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        rad: 1,
    },
    Unit {
        name: "kg",
        kg: 1,
        m: 0,
        s: 0,
        rad: 0,
    },
    Unit {
        name: "kg.m2",
        kg: 1,
        m: 2,
        s: 0,
        rad: 0,
    },
    Unit {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        rad: 0,
    },
    Unit {
        name: "rad/s",
        kg: 0,
        m: 0,
        s: -1,
        rad: 1,
    },
    Unit {
        name: "m/s2",
        kg: 0,
        m: 1,
        s: -2,
        rad: 0,
    },
    Unit {
        name: "rad/s2",
        kg: 0,
        m: 0,
        s: -2,
        rad: 1,
    },
    Unit {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        rad: 0,
    },
    Unit {
        name: "N.m",
        kg: 1,
        m: 2,
        s: -2,
        rad: 0,
    },
    Unit {
        name: "J",
        kg: 1,
        m: 2,
        s: -2,
        rad: 0,
    },
    Unit {
        name: "N.m/rad",
        kg: 1,
        m: 2,
        s: -2,
        rad: -1,
    },
    Unit {
        name: "N.m.s/rad",
        kg: 1,
        m: 2,
        s: -1,
        rad: -1,
    },
    Unit {
        name: "N.s/m",
        kg: 1,
        m: 0,
        s: -1,
        rad: 0,
    },
    Unit {
        name: "Hz",
        kg: 0,
        m: 0,
        s: -1,
        rad: 0,
    },
];

macro_rules! variable_ids {
    ($($id:ident),* $(,)?) => {
        /// Identity of each variable, in table order.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        #[repr(u32)]
        pub enum Var { $($id),* }
        impl Var {
            /// All variables in table order.
            pub const ALL: &'static [Var] = &[$(Var::$id),*];
        }
    };
}

variable_ids!(
    Time,
    L1,
    L2,
    L3,
    D0,
    H0,
    Alpha0,
    Beta0,
    K1,
    K2,
    K3,
    C1,
    C2,
    C3,
    Cx,
    Cy,
    Ctheta,
    Mass,
    Inertia,
    Gravity,
    StartAtEquilibrium,
    Q0X,
    Q0Y,
    Q0Theta,
    Q0Vx,
    Q0Vy,
    Q0Omega,
    ExcitationAmplitudeX,
    ExcitationAmplitudeY,
    ExcitationAmplitudeTheta,
    ExcitationFStart,
    ExcitationFEnd,
    ExcitationDuration,
    SolverMethod,
    SolverRelativeTolerance,
    SolverAbsoluteTolerance,
    SolverFixedStep,
    SolverMaxStep,
    SolverInterpolate,
    SolverMaxStepsPerCommunicationStep,
    BaseVelocitySource,
    InputExtrapolationOrder,
    BaseX,
    BaseY,
    BaseTheta,
    BaseVx,
    BaseVy,
    BaseOmega,
    PlatformX,
    PlatformY,
    PlatformTheta,
    PlatformVx,
    PlatformVy,
    PlatformOmega,
    PlatformAx,
    PlatformAy,
    PlatformAlpha,
    DeflectionX,
    DeflectionY,
    DeflectionTheta,
    DeflectionCompression,
    BaseFx,
    BaseFy,
    BaseTorque,
    EnergyPotential,
    EnergyKinetic,
    EnergyDissipated,
    EnergyBaseWork,
    Leg1Alpha,
    Leg1Beta,
    Leg1Gamma,
    Leg2Alpha,
    Leg2Beta,
    Leg2Gamma,
    Leg3Alpha,
    Leg3Beta,
    Leg3Gamma,
    Leg4Alpha,
    Leg4Beta,
    Leg4Gamma,
    DerPlatformX,
    DerPlatformY,
    DerPlatformTheta,
    DerPlatformVx,
    DerPlatformVy,
    DerPlatformOmega,
    RodMass1,
    RodMass2,
);

/// Number of variables.
pub const VARIABLE_COUNT: usize = Var::ALL.len();

impl Var {
    /// Value reference.
    #[inline]
    pub const fn vr(self) -> u32 {
        self as u32
    }
    /// Index into value arrays.
    #[inline]
    pub const fn index(self) -> usize {
        self as usize
    }
    /// The table entry.
    #[inline]
    pub fn info(self) -> &'static Variable {
        &VARIABLES[self.index()]
    }
}

const fn base(id: Var, name: &'static str, description: &'static str) -> Variable {
    Variable {
        id,
        name,
        description,
        value_type: ValueType::Real,
        causality: Causality::Local,
        variability: Variability::Continuous,
        start: None,
        unit: None,
        min: None,
        max: None,
        feedthrough: Feedthrough::None,
        derivative_of: None,
        nominal: None,
    }
}

const fn parameter(
    id: Var,
    name: &'static str,
    variability: Variability,
    start: f64,
    unit: Option<&'static str>,
    min: Option<f64>,
    description: &'static str,
) -> Variable {
    Variable {
        causality: Causality::Parameter,
        variability,
        start: Some(start),
        unit,
        min,
        ..base(id, name, description)
    }
}

const fn fixed(
    id: Var,
    name: &'static str,
    start: f64,
    unit: &'static str,
    min: Option<f64>,
    description: &'static str,
) -> Variable {
    parameter(
        id,
        name,
        Variability::Fixed,
        start,
        Some(unit),
        min,
        description,
    )
}

const fn tunable(
    id: Var,
    name: &'static str,
    start: f64,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    parameter(
        id,
        name,
        Variability::Tunable,
        start,
        Some(unit),
        Some(0.0),
        description,
    )
}

const fn input(
    id: Var,
    name: &'static str,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        causality: Causality::Input,
        start: Some(0.0),
        unit: Some(unit),
        ..base(id, name, description)
    }
}

const fn output(
    id: Var,
    name: &'static str,
    unit: Option<&'static str>,
    feedthrough: Feedthrough,
    description: &'static str,
) -> Variable {
    Variable {
        causality: Causality::Output,
        unit,
        feedthrough,
        ..base(id, name, description)
    }
}

/// An output that is also a Model Exchange state (platform pose and velocity):
/// no feedthrough, with the nominal value the importer's solver scales by.
const fn state_output(
    id: Var,
    name: &'static str,
    unit: &'static str,
    nominal: f64,
    description: &'static str,
) -> Variable {
    Variable {
        nominal: Some(nominal),
        ..output(id, name, Some(unit), Feedthrough::None, description)
    }
}

const fn hinge(id: Var, name: &'static str, description: &'static str) -> Variable {
    Variable {
        unit: Some("rad"),
        ..base(id, name, description)
    }
}

const fn derivative(
    id: Var,
    name: &'static str,
    state: Var,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        unit: Some(unit),
        derivative_of: Some(state),
        ..base(id, name, description)
    }
}

const POSITIVE: Option<f64> = Some(0.0);

/// The table. Index = value reference = `Var` discriminant.
pub static VARIABLES: [Variable; VARIABLE_COUNT] = [
    Variable {
        causality: Causality::Independent,
        unit: Some("s"),
        ..base(Var::Time, "time", "Simulation time")
    },
    fixed(Var::L1, "l1", 12e-3, "m", POSITIVE, "Length of rod 1 (base hinge I to middle hinge II)"),
    fixed(Var::L2, "l2", 14e-3, "m", POSITIVE, "Length of rod 2 (middle hinge II to platform hinge III)"),
    fixed(Var::L3, "l3", 5e-3, "m", Some(0.0), "Half spacing of the two platform hinges of a leg pair"),
    fixed(Var::D0, "d0", 12e-3, "m", POSITIVE, "Distance of a leg pair's centre from the platform reference point"),
    fixed(Var::H0, "h0", 20e-3, "m", POSITIVE, "Reference height that normalises the compression (deflection.compression = -deflection.y/h0)"),
    fixed(Var::Alpha0, "alpha0", 0.48 * PI, "rad", Some(0.0), "Undeformed angle of hinge I (base)"),
    fixed(Var::Beta0, "beta0", 0.71 * PI, "rad", Some(0.0), "Undeformed angle of hinge II (between the rods)"),
    tunable(Var::K1, "k1", DEFAULT_HINGE_STIFFNESS[0], "N.m/rad", "Torsional stiffness of hinge I"),
    tunable(Var::K2, "k2", DEFAULT_HINGE_STIFFNESS[1], "N.m/rad", "Torsional stiffness of hinge II"),
    tunable(Var::K3, "k3", DEFAULT_HINGE_STIFFNESS[2], "N.m/rad", "Torsional stiffness of hinge III"),
    tunable(Var::C1, "c1", 1.2e-4, "N.m.s/rad", "Viscous damping of hinge I"),
    tunable(Var::C2, "c2", 1.2e-4, "N.m.s/rad", "Viscous damping of hinge II"),
    tunable(Var::C3, "c3", 1.2e-4, "N.m.s/rad", "Viscous damping of hinge III"),
    tunable(Var::Cx, "cx", 0.0, "N.s/m", "Extra viscous damping on the relative horizontal coordinate (paper Eq. 9)"),
    tunable(Var::Cy, "cy", 0.0, "N.s/m", "Extra viscous damping on the relative vertical coordinate (paper Eq. 9)"),
    tunable(Var::Ctheta, "ctheta", 0.0, "N.m.s/rad", "Extra viscous damping on the relative pitch (paper Eq. 9)"),
    fixed(Var::Mass, "m", 1.086, "kg", POSITIVE, "Payload mass (platform and load)"),
    fixed(Var::Inertia, "I", 2.0e-4, "kg.m2", POSITIVE, "Rotational inertia of the payload about its reference point (its centre of mass)"),
    fixed(Var::Gravity, "g", 9.81, "m/s2", Some(0.0), "Gravitational acceleration, along -Y"),
    Variable {
        value_type: ValueType::Boolean,
        ..parameter(
            Var::StartAtEquilibrium,
            "startAtEquilibrium",
            Variability::Fixed,
            1.0,
            None,
            None,
            "Start at static equilibrium, at rest relative to the base; otherwise start at q0",
        )
    },
    fixed(Var::Q0X, "q0.x", 0.0, "m", None, "Initial relative horizontal displacement (used when startAtEquilibrium = false)"),
    fixed(Var::Q0Y, "q0.y", -10e-3, "m", None, "Initial relative vertical displacement, negative is compression (used when startAtEquilibrium = false)"),
    fixed(Var::Q0Theta, "q0.theta", 0.0, "rad", None, "Initial relative pitch (used when startAtEquilibrium = false)"),
    fixed(Var::Q0Vx, "q0.vx", 0.0, "m/s", None, "Initial relative horizontal velocity (used when startAtEquilibrium = false)"),
    fixed(Var::Q0Vy, "q0.vy", 0.0, "m/s", None, "Initial relative vertical velocity (used when startAtEquilibrium = false)"),
    fixed(Var::Q0Omega, "q0.omega", 0.0, "rad/s", None, "Initial relative pitch rate (used when startAtEquilibrium = false)"),
    fixed(Var::ExcitationAmplitudeX, "excitation.amplitudeX", 0.0, "m", None, "Built-in sweep: amplitude of the horizontal base motion (0 = off)"),
    fixed(Var::ExcitationAmplitudeY, "excitation.amplitudeY", 0.0, "m", None, "Built-in sweep: amplitude of the vertical base motion (0 = off)"),
    fixed(Var::ExcitationAmplitudeTheta, "excitation.amplitudeTheta", 0.0, "rad", None, "Built-in sweep: amplitude of the base pitch (0 = off)"),
    fixed(Var::ExcitationFStart, "excitation.fStart", 0.0, "Hz", Some(0.0), "Built-in sweep: frequency at t = 0"),
    fixed(Var::ExcitationFEnd, "excitation.fEnd", 30.0, "Hz", Some(0.0), "Built-in sweep: frequency at t = duration and after (equal to fStart: a harmonic)"),
    fixed(Var::ExcitationDuration, "excitation.duration", 60.0, "s", POSITIVE, "Built-in sweep: duration T of the linear sweep"),
    Variable {
        value_type: ValueType::Enumeration(&SOLVER_METHOD),
        ..parameter(Var::SolverMethod, "solver.method", Variability::Fixed, 1.0, None, None, "Integration method")
    },
    parameter(Var::SolverRelativeTolerance, "solver.relativeTolerance", Variability::Fixed, 1e-8, None, POSITIVE, "Relative tolerance of the adaptive method (a tolerance from the master's setup replaces it)"),
    parameter(Var::SolverAbsoluteTolerance, "solver.absoluteTolerance", Variability::Fixed, 1e-10, None, POSITIVE, "Absolute tolerance of the adaptive method, in state units (m, rad, m/s, rad/s)"),
    fixed(Var::SolverFixedStep, "solver.fixedStep", 1e-4, "s", POSITIVE, "Largest internal step of RungeKutta4 (each communication step is split into equal steps no larger)"),
    fixed(Var::SolverMaxStep, "solver.maxStep", 1e-2, "s", POSITIVE, "Largest internal step of the adaptive method"),
    Variable {
        value_type: ValueType::Boolean,
        ..parameter(
            Var::SolverInterpolate,
            "solver.interpolateCommunicationPoints",
            Variability::Fixed,
            0.0,
            None,
            None,
            "Adaptive method only: while the inputs leave the base motion unchanged (constant inputs, built-in excitation), step across communication points and take the state there from the continuous extension (order 4) instead of shortening steps to land on each; fewer evaluations at small communication steps",
        )
    },
    Variable {
        value_type: ValueType::Integer,
        ..parameter(
            Var::SolverMaxStepsPerCommunicationStep,
            "solver.maxStepsPerCommunicationStep",
            Variability::Fixed,
            1.0e6,
            None,
            Some(1.0),
            "Most internal steps one doStep may take (each a few microseconds: 6 evaluations for DormandPrince45, 12-15 for DormandPrince853); a step that needs more is discarded at its last good time, so no request can keep the FMU busy without end",
        )
    },
    Variable {
        value_type: ValueType::Enumeration(&VELOCITY_SOURCE),
        ..parameter(Var::BaseVelocitySource, "baseVelocitySource", Variability::Fixed, 3.0, None, None, "Where the base velocity comes from (Automatic: derived from the displacement inputs in Co-Simulation, the velocity inputs in Model Exchange)")
    },
    Variable {
        value_type: ValueType::Integer,
        max: Some(2.0),
        ..parameter(
            Var::InputExtrapolationOrder,
            "inputExtrapolationOrder",
            Variability::Fixed,
            2.0,
            None,
            Some(0.0),
            "Order of the base-pose extrapolation inside a step when the velocity is derived from displacement (0 hold, 1 linear, 2 quadratic)",
        )
    },
    input(Var::BaseX, "base.x", "m", "Base horizontal displacement"),
    input(Var::BaseY, "base.y", "m", "Base vertical displacement"),
    input(Var::BaseTheta, "base.theta", "rad", "Base pitch"),
    input(Var::BaseVx, "base.vx", "m/s", "Base horizontal velocity (used when baseVelocitySource = FromInputs)"),
    input(Var::BaseVy, "base.vy", "m/s", "Base vertical velocity (used when baseVelocitySource = FromInputs)"),
    input(Var::BaseOmega, "base.omega", "rad/s", "Base pitch rate (used when baseVelocitySource = FromInputs)"),
    state_output(Var::PlatformX, "platform.x", "m", 1e-3, "Platform absolute horizontal displacement"),
    state_output(Var::PlatformY, "platform.y", "m", 1e-3, "Platform absolute vertical displacement from the unloaded configuration"),
    state_output(Var::PlatformTheta, "platform.theta", "rad", 1e-2, "Platform absolute pitch"),
    state_output(Var::PlatformVx, "platform.vx", "m/s", 1e-2, "Platform absolute horizontal velocity"),
    state_output(Var::PlatformVy, "platform.vy", "m/s", 1e-2, "Platform absolute vertical velocity"),
    state_output(Var::PlatformOmega, "platform.omega", "rad/s", 1e-1, "Platform absolute pitch rate"),
    output(Var::PlatformAx, "platform.ax", Some("m/s2"), Feedthrough::BaseMotion, "Platform absolute horizontal acceleration"),
    output(Var::PlatformAy, "platform.ay", Some("m/s2"), Feedthrough::BaseMotion, "Platform absolute vertical acceleration"),
    output(Var::PlatformAlpha, "platform.alpha", Some("rad/s2"), Feedthrough::BaseMotion, "Platform absolute angular acceleration"),
    output(Var::DeflectionX, "deflection.x", Some("m"), Feedthrough::BasePose, "Relative horizontal displacement of the platform in the base frame"),
    output(Var::DeflectionY, "deflection.y", Some("m"), Feedthrough::BasePose, "Relative vertical displacement in the base frame (negative is compression)"),
    output(Var::DeflectionTheta, "deflection.theta", Some("rad"), Feedthrough::BasePose, "Relative pitch of the platform against the base"),
    output(Var::DeflectionCompression, "deflection.compression", None, Feedthrough::BasePose, "Normalised compression Ycomp = -deflection.y / h0"),
    output(Var::BaseFx, "base.fx", Some("N"), Feedthrough::BaseMotion, "Horizontal force the isolator puts on the base (inertial frame)"),
    output(Var::BaseFy, "base.fy", Some("N"), Feedthrough::BaseMotion, "Vertical force the isolator puts on the base (inertial frame)"),
    output(Var::BaseTorque, "base.torque", Some("N.m"), Feedthrough::BaseMotion, "Torque the isolator puts on the base, about the base reference point"),
    output(Var::EnergyPotential, "energy.potential", Some("J"), Feedthrough::BasePose, "Elastic energy of the hinges plus gravitational energy m g Y of the payload (and of the rods when they have mass; zero in the unloaded configuration with the base at zero)"),
    output(Var::EnergyKinetic, "energy.kinetic", Some("J"), Feedthrough::BaseMotion, "Kinetic energy of the payload (and of the rods, which move with the base, when they have mass)"),
    output(Var::EnergyDissipated, "energy.dissipated", Some("J"), Feedthrough::None, "Energy dissipated by all dampers since the start (Co-Simulation only: in Model Exchange the importer integrates the platform states alone, and this output stays 0)"),
    output(Var::EnergyBaseWork, "energy.baseWork", Some("J"), Feedthrough::None, "Work done by the base on the isolator since the start, including jumps of the base pose at communication points (kinetic + potential + dissipated - baseWork stays constant while the parameters are unchanged; Co-Simulation only: in Model Exchange this output stays 0)"),
    hinge(Var::Leg1Alpha, "leg[1].alpha", "Angle of hinge I of leg 1"),
    hinge(Var::Leg1Beta, "leg[1].beta", "Angle of hinge II of leg 1"),
    hinge(Var::Leg1Gamma, "leg[1].gamma", "Angle of hinge III of leg 1"),
    hinge(Var::Leg2Alpha, "leg[2].alpha", "Angle of hinge I of leg 2"),
    hinge(Var::Leg2Beta, "leg[2].beta", "Angle of hinge II of leg 2"),
    hinge(Var::Leg2Gamma, "leg[2].gamma", "Angle of hinge III of leg 2"),
    hinge(Var::Leg3Alpha, "leg[3].alpha", "Angle of hinge I of leg 3"),
    hinge(Var::Leg3Beta, "leg[3].beta", "Angle of hinge II of leg 3"),
    hinge(Var::Leg3Gamma, "leg[3].gamma", "Angle of hinge III of leg 3"),
    hinge(Var::Leg4Alpha, "leg[4].alpha", "Angle of hinge I of leg 4"),
    hinge(Var::Leg4Beta, "leg[4].beta", "Angle of hinge II of leg 4"),
    hinge(Var::Leg4Gamma, "leg[4].gamma", "Angle of hinge III of leg 4"),
    derivative(Var::DerPlatformX, "der(platform.x)", Var::PlatformX, "m/s", "Model Exchange: time derivative of the state platform.x"),
    derivative(Var::DerPlatformY, "der(platform.y)", Var::PlatformY, "m/s", "Model Exchange: time derivative of the state platform.y"),
    derivative(Var::DerPlatformTheta, "der(platform.theta)", Var::PlatformTheta, "rad/s", "Model Exchange: time derivative of the state platform.theta"),
    derivative(Var::DerPlatformVx, "der(platform.vx)", Var::PlatformVx, "m/s2", "Model Exchange: time derivative of the state platform.vx"),
    derivative(Var::DerPlatformVy, "der(platform.vy)", Var::PlatformVy, "m/s2", "Model Exchange: time derivative of the state platform.vy"),
    derivative(Var::DerPlatformOmega, "der(platform.omega)", Var::PlatformOmega, "rad/s2", "Model Exchange: time derivative of the state platform.omega"),
    // Appended after the Model Exchange variables so that no value reference moves.
    fixed(Var::RodMass1, "rodMass1", 0.0, "kg", Some(0.0), "Mass of each rod 1 (base hinge I to hinge II), a uniform slender bar; 0 = the paper's massless legs (MODEL.md section 9)"),
    fixed(Var::RodMass2, "rodMass2", 0.0, "kg", Some(0.0), "Mass of each rod 2 (hinge II to platform hinge III), a uniform slender bar; 0 = massless"),
];

/// The Model Exchange continuous states, in state-vector order.
pub const STATES: [Var; 6] = [
    Var::PlatformX,
    Var::PlatformY,
    Var::PlatformTheta,
    Var::PlatformVx,
    Var::PlatformVy,
    Var::PlatformOmega,
];

/// Their derivatives, in the same order.
pub const STATE_DERIVATIVES: [Var; 6] = [
    Var::DerPlatformX,
    Var::DerPlatformY,
    Var::DerPlatformTheta,
    Var::DerPlatformVx,
    Var::DerPlatformVy,
    Var::DerPlatformOmega,
];

/// Whether `var` is a Model Exchange continuous state.
pub fn is_state(var: Var) -> bool {
    STATES.contains(&var)
}

/// The variable with this value reference, if any.
#[inline]
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    VARIABLES.get(vr as usize)
}

/// The variable with this name, if any.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Parameters;

    #[test]
    fn ids_match_positions_and_names_are_unique() {
        for (index, variable) in VARIABLES.iter().enumerate() {
            assert_eq!(variable.id.index(), index, "{}", variable.name);
            assert_eq!(by_name(variable.name).map(|v| v.id), Some(variable.id));
        }
    }

    #[test]
    fn start_values_are_the_model_defaults() {
        let p = Parameters::default();
        let expect = [
            (Var::L1, p.rod1_length),
            (Var::L2, p.rod2_length),
            (Var::L3, p.hinge_offset),
            (Var::D0, p.pair_distance),
            (Var::H0, p.reference_height),
            (Var::Alpha0, p.alpha0),
            (Var::Beta0, p.beta0),
            (Var::K1, p.hinge_stiffness[0]),
            (Var::K2, p.hinge_stiffness[1]),
            (Var::K3, p.hinge_stiffness[2]),
            (Var::C1, p.hinge_damping[0]),
            (Var::C2, p.hinge_damping[1]),
            (Var::C3, p.hinge_damping[2]),
            (Var::Cx, p.generalised_damping[0]),
            (Var::Cy, p.generalised_damping[1]),
            (Var::Ctheta, p.generalised_damping[2]),
            (Var::Mass, p.mass),
            (Var::Inertia, p.inertia),
            (Var::Gravity, p.gravity),
        ];
        for (var, value) in expect {
            assert_eq!(var.info().start, Some(value), "{}", var.info().name);
        }
    }

    #[test]
    fn every_unit_used_is_defined_and_every_parameter_and_input_has_a_start() {
        for v in &VARIABLES {
            if let Some(unit) = v.unit {
                assert!(
                    UNITS.iter().any(|u| u.name == unit),
                    "{}: unit {unit}",
                    v.name
                );
            }
            let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input);
            assert_eq!(v.start.is_some(), needs_start, "{}", v.name);
        }
    }
}

/// Parameter groups, for the dependencies below.
mod groups {
    use super::Var::{self, *};
    pub const GEOMETRY: &[Var] = &[L1, L2, L3, D0, Alpha0, Beta0];
    pub const STIFFNESS: &[Var] = &[K1, K2, K3];
    pub const DAMPING: &[Var] = &[C1, C2, C3, Cx, Cy, Ctheta];
    pub const LOAD: &[Var] = &[Mass, Gravity];
    /// The rods' masses (`MODEL.md` §9).
    pub const RODS: &[Var] = &[RodMass1, RodMass2];
    pub const START_POSE: &[Var] = &[StartAtEquilibrium, Q0X, Q0Y, Q0Theta];
    pub const START_VELOCITY: &[Var] = &[Q0Vx, Q0Vy, Q0Omega];
    pub const BASE_POSE: &[Var] = &[BaseX, BaseY, BaseTheta];
    pub const BASE_VELOCITY: &[Var] = &[BaseVx, BaseVy, BaseOmega];
    /// The built-in sweep.
    pub const SWEEP: &[Var] = &[
        ExcitationAmplitudeX,
        ExcitationAmplitudeY,
        ExcitationAmplitudeTheta,
        ExcitationFStart,
        ExcitationFEnd,
        ExcitationDuration,
    ];
    /// What sets the base velocity at the start: the sweep's rate at t = 0
    /// and, with velocity from inputs, the velocity inputs.
    pub const BASE_RATE: &[Var] = &[
        ExcitationAmplitudeX,
        ExcitationAmplitudeY,
        ExcitationAmplitudeTheta,
        ExcitationFStart,
        ExcitationFEnd,
        ExcitationDuration,
        BaseVelocitySource,
    ];
}

fn sorted(mut vars: Vec<Var>) -> Vec<Var> {
    vars.sort_by_key(|v| v.vr());
    vars.dedup();
    vars
}

/// Knowns an output depends on directly at a communication point: inputs,
/// parameters and time (the FMU's state is implied). FMI 2.0 lists only the
/// inputs and time, its knowns at communication points.
pub fn output_dependencies(output: Var) -> Vec<Var> {
    use groups::*;
    use Var::*;
    let info = output.info();
    debug_assert_eq!(info.causality, Causality::Output);
    let mut vars: Vec<Var> = Vec::new();
    // The base motion is the reconstructed inputs plus the built-in sweep at the current time.
    let base_motion_settings = [Time, BaseVelocitySource, InputExtrapolationOrder];
    match info.feedthrough {
        Feedthrough::None => {}
        Feedthrough::BasePose => {
            vars.extend_from_slice(BASE_POSE);
            vars.extend_from_slice(&base_motion_settings);
            vars.extend_from_slice(SWEEP);
        }
        Feedthrough::BaseMotion => {
            vars.extend_from_slice(BASE_POSE);
            vars.extend_from_slice(BASE_VELOCITY);
            vars.extend_from_slice(&base_motion_settings);
            vars.extend_from_slice(SWEEP);
        }
    }
    match output {
        PlatformAx | PlatformAy | PlatformAlpha | BaseFx | BaseFy | BaseTorque => {
            vars.extend_from_slice(GEOMETRY);
            vars.extend_from_slice(STIFFNESS);
            vars.extend_from_slice(DAMPING);
            // With massive rods every acceleration and load depends on all of
            // the inertia (one coupled solve); massless, each on its own part.
            vars.extend_from_slice(RODS);
            match output {
                PlatformAx | PlatformAy => vars.extend_from_slice(LOAD),
                PlatformAlpha => vars.push(Inertia),
                _ => {}
            }
        }
        DeflectionX | DeflectionY | DeflectionTheta => vars.extend_from_slice(GEOMETRY),
        DeflectionCompression => {
            vars.extend_from_slice(GEOMETRY);
            vars.push(H0);
        }
        EnergyPotential => {
            vars.extend_from_slice(GEOMETRY);
            vars.extend_from_slice(STIFFNESS);
            vars.extend_from_slice(LOAD);
            vars.extend_from_slice(RODS);
        }
        EnergyKinetic => {
            vars.extend_from_slice(&[Mass, Inertia]);
            vars.extend_from_slice(GEOMETRY);
            vars.extend_from_slice(RODS);
        }
        _ => {}
    }
    sorted(vars)
}

/// Knowns an output depends on at initialization: inputs and parameters
/// (all parameters have `initial = exact`).
pub fn initial_dependencies(output: Var) -> Vec<Var> {
    use groups::*;
    use Var::*;
    // The start pose: the equilibrium (geometry, stiffness, load, base pitch)
    // or q0, placed on the base pose.
    let pose: Vec<Var> = [GEOMETRY, STIFFNESS, LOAD, RODS, START_POSE, BASE_POSE].concat();
    let velocity: Vec<Var> = [&pose[..], START_VELOCITY, BASE_VELOCITY, BASE_RATE].concat();
    let mut vars = match output {
        PlatformX | PlatformY | PlatformTheta | DeflectionX | DeflectionY | DeflectionTheta
        | EnergyPotential => pose,
        DeflectionCompression => [&pose[..], &[H0]].concat(),
        PlatformVx | PlatformVy | PlatformOmega => velocity,
        EnergyKinetic => [&velocity[..], &[Inertia]].concat(),
        PlatformAx | PlatformAy | PlatformAlpha | BaseFx | BaseFy | BaseTorque => {
            [&velocity[..], DAMPING, &[Inertia]].concat()
        }
        // Integrals from the start: zero at initialization.
        EnergyDissipated | EnergyBaseWork => Vec::new(),
        _ => Vec::new(),
    };
    vars.retain(|v| v.info().causality != Causality::Output);
    sorted(vars)
}

/// The token that ties the binary to its `modelDescription.xml` (FMI 2.0
/// `guid`, FMI 3.0 `instantiationToken`): a hash of everything in the table
/// that the binary's value handling depends on, formatted as a GUID.
pub fn instantiation_token() -> &'static str {
    static TOKEN: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    TOKEN.get_or_init(|| {
        // FNV-1a, 128 bits from two differently seeded 64-bit passes.
        let mut text = String::new();
        for v in &VARIABLES {
            text.push_str(&format!(
                "{}|{}|{:?}|{:?}|{:?}|{:?};",
                v.id.vr(),
                v.name,
                v.value_type,
                v.causality,
                v.variability,
                v.start.map(f64::to_bits)
            ));
        }
        let hash = |seed: u64| {
            text.bytes()
                .fold(seed, |h, b| (h ^ u64::from(b)).wrapping_mul(0x100000001b3))
        };
        let (a, b) = (hash(0xcbf29ce484222325), hash(0x84222325cbf29ce4));
        format!(
            "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
            a >> 32,
            (a >> 16) & 0xffff,
            a & 0xffff,
            b >> 48,
            b & 0xffff_ffff_ffff
        )
    })
}

/// Model Exchange: the continuous states an output or a state derivative
/// depends on directly (knowns besides the inputs, parameters and time of
/// [`output_dependencies`]). A state that is an output depends on itself.
pub fn state_dependencies(unknown: Var) -> Vec<Var> {
    use Var::*;
    const POSE: &[Var] = &[PlatformX, PlatformY, PlatformTheta];
    const VELOCITY: &[Var] = &[PlatformVx, PlatformVy, PlatformOmega];
    match unknown {
        PlatformX | PlatformY | PlatformTheta | PlatformVx | PlatformVy | PlatformOmega => {
            vec![unknown]
        }
        PlatformAx | PlatformAy | PlatformAlpha | BaseFx | BaseFy | BaseTorque | DerPlatformVx
        | DerPlatformVy | DerPlatformOmega => [POSE, VELOCITY].concat(),
        DeflectionX | DeflectionY | DeflectionTheta | DeflectionCompression | EnergyPotential => {
            POSE.to_vec()
        }
        // The rods' velocity depends on the pose as well.
        EnergyKinetic => [POSE, VELOCITY].concat(),
        DerPlatformX => vec![PlatformVx],
        DerPlatformY => vec![PlatformVy],
        DerPlatformTheta => vec![PlatformOmega],
        _ => Vec::new(),
    }
}

/// The output with the same value as a state derivative: the velocity for
/// `der(pose)`, the acceleration for `der(velocity)`.
pub fn derivative_output(derivative: Var) -> Var {
    use Var::*;
    match derivative {
        DerPlatformX => PlatformVx,
        DerPlatformY => PlatformVy,
        DerPlatformTheta => PlatformOmega,
        DerPlatformVx => PlatformAx,
        DerPlatformVy => PlatformAy,
        DerPlatformOmega => PlatformAlpha,
        other => other,
    }
}

/// Knowns (inputs, parameters, time) a state derivative depends on directly.
pub fn derivative_dependencies(derivative: Var) -> Vec<Var> {
    let output = derivative_output(derivative);
    if is_state(output) {
        // der(pose) = velocity: a state, nothing else.
        Vec::new()
    } else {
        output_dependencies(output)
    }
}

/// Knowns a state derivative depends on at initialization.
pub fn derivative_initial_dependencies(derivative: Var) -> Vec<Var> {
    initial_dependencies(derivative_output(derivative))
}

crate::fmi::rules::variable_rules_from_fields!(Variable);
