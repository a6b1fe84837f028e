//! What a view of a model draws, from the model file's `[visual]`: named points (whose
//! positions `LagrangianModel::visual_positions` computes from q), the links between them
//! and simple bodies at them.

/// A length of the view: a number in metres or a parameter's value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Size {
    /// A fixed length, in metres.
    Metres(f64),
    /// The value of the parameter with this index (in `PARAMETERS` order).
    Parameter(usize),
}

impl Size {
    /// Its value under the parameters `params` (in `PARAMETERS` order); `None` when it is
    /// not a positive finite length there.
    pub fn value(self, params: &[f64]) -> Option<f64> {
        let x = match self {
            Size::Metres(x) => x,
            Size::Parameter(k) => *params.get(k)?,
        };
        (x.is_finite() && x > 0.0).then_some(x)
    }
}

/// What a link is, which sets how it is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkKind {
    /// A rigid member: tower, boom, jib, girder.
    Beam,
    /// A hoist rope.
    Rope,
    /// A cable other than the hoist rope (a bifilar suspension, a stay).
    Cable,
}

impl LinkKind {
    /// Its name, as in the model file.
    pub fn as_str(self) -> &'static str {
        match self {
            LinkKind::Beam => "beam",
            LinkKind::Rope => "rope",
            LinkKind::Cable => "cable",
        }
    }
}

/// A straight link between two points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// Its name in the model file.
    pub name: &'static str,
    /// The point it starts at (a column of `visual_positions`).
    pub from: usize,
    /// The point it ends at.
    pub to: usize,
    /// What it is.
    pub kind: LinkKind,
    /// Its radius; `None` lets the view choose one from the scene's size.
    pub radius: Option<Size>,
}

/// The shape of a body, with its sizes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A sphere of this radius (`None`: the view sizes it).
    Sphere(Option<Size>),
    /// A box with edges along the model's axes: x, y and z lengths.
    Box(Option<[Size; 3]>),
    /// A cylinder with a vertical axis: radius and height.
    Cylinder(Option<[Size; 2]>),
}

/// A body centred at a point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Its name in the model file.
    pub name: &'static str,
    /// The point it is centred at.
    pub at: usize,
    /// Its shape and sizes.
    pub shape: Shape,
}

/// Everything a view draws of a model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scene {
    /// The points' names, in the order of the columns of `visual_positions`.
    pub points: &'static [&'static str],
    /// Links between points.
    pub links: &'static [Link],
    /// Bodies at points.
    pub bodies: &'static [Body],
    /// The point whose path is drawn (the payload), if any.
    pub trace: Option<usize>,
}
