//! Why a metric has no value at a pose, and the metric type that carries it.

/// Why a metric has no value at this pose. Written as an empty CSV field with
/// [`Undefined::reason`] in the `undefined` column; "∞" in the UI where
/// [`Undefined::at_infinity`], "—" otherwise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Undefined {
    NoSpring,
    NoDamper,
    /// Anti-geometry: the side-view line from the reaction point to the SVIC is vertical.
    VerticalForceLine,
    NotDriven,
    /// Multi-link steer axis: rack travel does not rotate the knuckle.
    RackDoesNotTurnKnuckle,
    HorizontalSteerAxis,
    /// An instant centre: the knuckle does not turn in that view.
    NoTurnInView,
    /// An instant centre more than 10 km away.
    BeyondTenKilometres,
    NoStrut,
    /// The geometric roll centre of a five-link.
    NoClassicalConstruction,
    ArmPlanesCoincide,
    /// A roll centre: a contact patch has no velocity to draw a line along.
    ContactPatchStill,
    /// A roll centre: the left and right lines are one line.
    LinesCoincide,
    /// A roll centre: the left and right lines are parallel.
    LinesParallel,
    /// Ackermann: the wheels point straight ahead.
    StraightAhead,
    NoRocker,
    NoBarLinks,
    NoDriveShaft,
    NoHeaveSpring,
    /// A drop link cannot reach its bar lever at this pose (the mechanism locks).
    RodCannotReach,
    /// The pushrod cannot reach its rocker at this pose.
    PushrodCannotReach,
    /// A lever at a dead point: its rod lies along the lever end's path.
    LeverAtDeadPoint,
    /// The pushrod's force ratio: wheel travel does not move the rod's outer end along it.
    RodDoesNotMove,
}

impl Undefined {
    /// The reason as the CSV's `undefined` column and the UI's tooltips give it.
    pub fn reason(self) -> &'static str {
        match self {
            Undefined::NoSpring => "no spring points in the design",
            Undefined::NoDamper => "no damper points in the design",
            Undefined::VerticalForceLine => "the side-view force line is vertical",
            Undefined::NotDriven => "the axle is not driven",
            Undefined::RackDoesNotTurnKnuckle => "rack motion does not turn the knuckle",
            Undefined::HorizontalSteerAxis => "the steer axis is horizontal",
            Undefined::NoTurnInView => "the knuckle does not turn in this view: centre at infinity",
            Undefined::BeyondTenKilometres => "instant centre beyond 10 km: treated as at infinity",
            Undefined::NoStrut => "no strut",
            Undefined::NoClassicalConstruction => "no classical construction for a five-link",
            Undefined::ArmPlanesCoincide => "the arm planes coincide",
            Undefined::ContactPatchStill => "a contact patch does not move",
            Undefined::LinesCoincide => "left and right lines coincide",
            Undefined::LinesParallel => "left and right lines are parallel: at infinity",
            Undefined::StraightAhead => "wheels straight ahead",
            Undefined::NoRocker => "no pushrod and rocker in the design",
            Undefined::NoBarLinks => "no anti-roll bar points in the design",
            Undefined::NoDriveShaft => "no drive shaft points in the design",
            Undefined::NoHeaveSpring => "no heave spring points in the design",
            Undefined::RodCannotReach => "the drop link cannot reach the bar's lever: locked",
            Undefined::PushrodCannotReach => "the pushrod cannot reach the rocker: locked",
            Undefined::LeverAtDeadPoint => "a rocker or bar lever at a dead point",
            Undefined::RodDoesNotMove => "travel does not move the pushrod: force ratio infinite",
        }
    }

    /// Whether the value is missing only because the design lacks an optional mechanism
    /// (rocker, bar points, drive shaft, heave spring): a table leaves such columns out.
    pub fn absent_mechanism(self) -> bool {
        matches!(
            self,
            Undefined::NoRocker
                | Undefined::NoBarLinks
                | Undefined::NoDriveShaft
                | Undefined::NoHeaveSpring
        )
    }

    /// Whether the value is undefined because it lies at infinity (a length or a centre).
    pub fn at_infinity(self) -> bool {
        matches!(
            self,
            Undefined::NoTurnInView
                | Undefined::BeyondTenKilometres
                | Undefined::LinesParallel
                | Undefined::RodDoesNotMove
        )
    }
}

impl std::fmt::Display for Undefined {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.reason())
    }
}

/// A metric that may be undefined.
pub type Metric = Result<f64, Undefined>;
