//! What a model is, as Python shows it: in, a compiled model or a model file run through the
//! pipeline; out, its id, title, source, coordinates with their domains, parameters with their
//! defaults, and inputs with their bounds, owned, so both kinds of model are described alike.

pub use build_tools::parse::{Domain, InputDescription as Input};

/// A coordinate.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordinate {
    pub name: String,
    pub unit: String,
    pub doc: String,
    /// Its domain, the condition as written ("finite" when unbounded).
    pub domain: Domain,
}

/// A parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub unit: String,
    pub doc: String,
    pub default: f64,
}

/// A model's description.
#[derive(Clone, Debug, PartialEq)]
pub struct Description {
    pub id: String,
    pub title: String,
    pub source: String,
    pub coordinates: Vec<Coordinate>,
    pub parameters: Vec<Parameter>,
    pub inputs: Vec<Input>,
}

fn shown(text: &str) -> String {
    if text.is_empty() { "finite" } else { text }.to_owned()
}

impl Description {
    /// The description of a compiled model.
    pub fn of_compiled(info: &dyn crane_models::Model) -> Description {
        Description {
            id: info.id().to_owned(),
            title: info.title().to_owned(),
            source: info.source().to_owned(),
            coordinates: info
                .coordinates()
                .iter()
                .map(|c| Coordinate {
                    name: c.name.to_owned(),
                    unit: c.unit.to_owned(),
                    doc: c.doc.to_owned(),
                    domain: Domain {
                        text: shown(c.domain.text),
                        lower: c.domain.lower,
                        upper: c.domain.upper,
                        lower_inclusive: c.domain.lower_inclusive,
                        upper_inclusive: c.domain.upper_inclusive,
                    },
                })
                .collect(),
            parameters: info
                .parameters()
                .iter()
                .map(|p| Parameter {
                    name: p.name.to_owned(),
                    unit: p.unit.to_owned(),
                    doc: p.doc.to_owned(),
                    default: p.default,
                })
                .collect(),
            inputs: info
                .inputs()
                .iter()
                .map(|i| Input {
                    name: i.name.to_owned(),
                    unit: i.unit.to_owned(),
                    doc: i.doc.to_owned(),
                    min: i.min,
                    max: i.max,
                })
                .collect(),
        }
    }

    /// The description of a model file, as its generated code would describe it.
    pub fn of_file(model: &build_tools::parse::ModelFile) -> Description {
        Description {
            id: model.id.clone(),
            title: model.title.clone(),
            source: model.source.clone(),
            coordinates: model
                .coordinates
                .iter()
                .map(|c| Coordinate {
                    name: c.name.text.clone(),
                    unit: c.unit.clone(),
                    doc: c.doc.clone(),
                    domain: Domain {
                        text: shown(&c.domain.text),
                        ..c.domain.clone()
                    },
                })
                .collect(),
            parameters: model
                .parameters
                .iter()
                .map(|p| Parameter {
                    name: p.name.text.clone(),
                    unit: p.unit.clone(),
                    doc: p.doc.clone(),
                    default: p.value,
                })
                .collect(),
            inputs: model.described_inputs(),
        }
    }
}
