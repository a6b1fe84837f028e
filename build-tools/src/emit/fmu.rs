//! Emit stage, FMI: a model's C as the sources of an FMI 2.0 FMU.
//!
//! In: the parsed model and its C ([`super::c`]). Out: the files of the archive, by their
//! path in it: `modelDescription.xml` and `sources/` (the model's C, `fmu.c` with the FMI
//! functions for model exchange and co-simulation, and the FMI 2.0 headers). Building the
//! binary and the archive is the caller's (`crane fmu`).
//!
//! The variables: the parameters (tunable, with their units, values and docs), the inputs
//! `u.<name>`, the continuous states q (by coordinate name) and q̇ (`<name>_dot`), both also
//! outputs, their derivatives `der(<name>)` and `der(<name>_dot)`, the energies
//! `energy.kinetic` and `energy.potential`, and the generalized forces `tau.<name>`. Model
//! text reaches the XML only as escaped attribute values.

use crate::parse::ModelFile;

/// The largest step of the co-simulation's Runge–Kutta integration, in seconds.
pub const COSIMULATION_STEP: f64 = 1e-3;

/// `text` as an XML attribute value: markup characters escaped, control characters
/// (which XML 1.0 cannot carry) as spaces.
fn attribute(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// A coordinate's start value: inside its domain, 0 where the domain allows it.
fn start(lower: Option<f64>, upper: Option<f64>) -> f64 {
    match (lower, upper) {
        (Some(lo), Some(hi)) if lo < 0.0 && 0.0 < hi => 0.0,
        (Some(lo), Some(hi)) => (lo + hi) / 2.0,
        (Some(lo), None) if lo < 0.0 => 0.0,
        (Some(lo), None) => lo + 1.0,
        (None, Some(hi)) if 0.0 < hi => 0.0,
        (None, Some(hi)) => hi - 1.0,
        (None, None) => 0.0,
    }
}

/// The value references of a model with `p` parameters, `m` inputs and `n` coordinates.
struct References {
    inputs: usize,
    q: usize,
    qd: usize,
    dq: usize,
    qdd: usize,
    kinetic: usize,
    potential: usize,
    forces: usize,
    end: usize,
}

impl References {
    fn new(p: usize, m: usize, n: usize) -> Self {
        let inputs = p;
        let q = inputs + m;
        let qd = q + n;
        let dq = qd + n;
        let qdd = dq + n;
        let kinetic = qdd + n;
        References {
            inputs,
            q,
            qd,
            dq,
            qdd,
            kinetic,
            potential: kinetic + 1,
            forces: kinetic + 2,
            end: kinetic + 2 + n,
        }
    }
}

/// One scalar variable of the description.
struct Variable {
    name: String,
    description: String,
    causality: &'static str,
    variability: &'static str,
    initial: Option<&'static str>,
    start: Option<f64>,
    unit: String,
    /// The 1-based index of the variable this one is the derivative of.
    derivative: Option<usize>,
}

/// A stable GUID for the FMU: drawn from everything the description and sources say, so
/// the same model file gives the same FMU and another model file another GUID.
fn guid(texts: &[&str]) -> String {
    let mut hashes = [0xcbf2_9ce4_8422_2325u64, 0x8422_2325_cbf2_9ce4u64];
    for (k, hash) in hashes.iter_mut().enumerate() {
        for text in texts {
            for byte in text.bytes().chain([k as u8]) {
                *hash ^= u64::from(byte);
                *hash = hash.wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    let hex = format!("{:016x}{:016x}", hashes[0], hashes[1]);
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// The files of the FMU of `model`, whose C is `header` (`<id>.h`) and `source` (`<id>.c`),
/// by their paths in the archive.
pub fn emit_fmu(model: &ModelFile, header: &str, source: &str) -> Vec<(String, String)> {
    let id = &model.id;
    let (p, m, n) = (
        model.parameters.len(),
        model.input_names().len(),
        model.coordinates.len(),
    );
    let refs = References::new(p, m, n);
    let guid = guid(&[id, header, source, include_str!("fmu.c.in")]);
    let fmu_c = fmu_source(model, &refs, &guid);
    let description = model_description(model, &refs, &guid);
    vec![
        ("modelDescription.xml".to_owned(), description),
        (format!("sources/{id}.h"), header.to_owned()),
        (format!("sources/{id}.c"), source.to_owned()),
        ("sources/fmu.c".to_owned(), fmu_c),
        (
            "sources/fmi2TypesPlatform.h".to_owned(),
            include_str!("fmi2/fmi2TypesPlatform.h").to_owned(),
        ),
        (
            "sources/fmi2FunctionTypes.h".to_owned(),
            include_str!("fmi2/fmi2FunctionTypes.h").to_owned(),
        ),
        (
            "sources/fmi2Functions.h".to_owned(),
            include_str!("fmi2/fmi2Functions.h").to_owned(),
        ),
    ]
}

fn fmu_source(model: &ModelFile, refs: &References, guid: &str) -> String {
    let starts: String = model
        .coordinates
        .iter()
        .enumerate()
        .map(|(i, c)| {
            format!(
                "    instance->x[{i}] = {};\n    instance->x[{}] = 0.0;\n",
                super::c::number(start(c.domain.lower, c.domain.upper)),
                model.coordinates.len() + i
            )
        })
        .collect();
    let body = include_str!("fmu.c.in")
        .replace("@HEADER_NAME@", &format!("{}.h", model.id))
        .replace("@PREFIX@", &format!("crane_{}", model.id))
        .replace("@GUID@", guid)
        .replace("@START_STATES@", starts.trim_end_matches('\n'))
        .replace("@N@", &model.coordinates.len().to_string())
        .replace("@M@", &model.input_names().len().to_string())
        .replace("@P@", &model.parameters.len().to_string())
        .replace("@VR_U@", &refs.inputs.to_string())
        .replace("@VR_QDD@", &refs.qdd.to_string())
        .replace("@VR_QD@", &refs.qd.to_string())
        .replace("@VR_DQ@", &refs.dq.to_string())
        .replace("@VR_Q@", &refs.q.to_string())
        .replace("@VR_TAU@", &refs.forces.to_string())
        .replace("@VR_T@", &refs.kinetic.to_string())
        .replace("@VR_V@", &refs.potential.to_string())
        .replace("@VR_END@", &refs.end.to_string())
        .replace("@STEP@", &format!("{COSIMULATION_STEP:?}"));
    format!("{}{body}", super::c::generated_mark(&model.path))
}

fn variables(model: &ModelFile) -> Vec<Variable> {
    let n = model.coordinates.len();
    let mut out = Vec::new();
    for p in &model.parameters {
        out.push(Variable {
            name: p.name.text.clone(),
            description: p.doc.clone(),
            causality: "parameter",
            variability: "tunable",
            initial: Some("exact"),
            start: Some(p.value),
            unit: p.unit.clone(),
            derivative: None,
        });
    }
    let declared = !model.shorthand_inputs();
    for (k, name) in model.input_names().iter().enumerate() {
        let (unit, doc) = match declared.then(|| &model.inputs[k]) {
            Some(input) => (input.unit.clone(), input.doc.clone()),
            None => (
                String::new(),
                format!("the generalized force on {name} (actuated = true)"),
            ),
        };
        out.push(Variable {
            name: format!("u.{name}"),
            description: doc,
            causality: "input",
            variability: "continuous",
            initial: None,
            start: Some(0.0),
            unit,
            derivative: None,
        });
    }
    let first_state = out.len() + 1;
    let velocity_unit = |u: &str| {
        if u.is_empty() {
            String::new()
        } else {
            format!("{u}/s")
        }
    };
    for c in &model.coordinates {
        out.push(Variable {
            name: c.name.text.clone(),
            description: c.doc.clone(),
            causality: "output",
            variability: "continuous",
            initial: Some("exact"),
            start: Some(start(c.domain.lower, c.domain.upper)),
            unit: c.unit.clone(),
            derivative: None,
        });
    }
    for c in &model.coordinates {
        out.push(Variable {
            name: format!("{}_dot", c.name.text),
            description: format!("velocity of {}", c.name.text),
            causality: "output",
            variability: "continuous",
            initial: Some("exact"),
            start: Some(0.0),
            unit: velocity_unit(&c.unit),
            derivative: None,
        });
    }
    for (i, c) in model.coordinates.iter().enumerate() {
        out.push(Variable {
            name: format!("der({})", c.name.text),
            description: format!("derivative of {}", c.name.text),
            causality: "local",
            variability: "continuous",
            initial: Some("calculated"),
            start: None,
            unit: velocity_unit(&c.unit),
            derivative: Some(first_state + i),
        });
    }
    for (i, c) in model.coordinates.iter().enumerate() {
        out.push(Variable {
            name: format!("der({}_dot)", c.name.text),
            description: format!("acceleration of {}", c.name.text),
            causality: "local",
            variability: "continuous",
            initial: Some("calculated"),
            start: None,
            unit: velocity_unit(&velocity_unit(&c.unit)),
            derivative: Some(first_state + n + i),
        });
    }
    for (name, doc) in [
        ("energy.kinetic", "kinetic energy T"),
        ("energy.potential", "potential energy V"),
    ] {
        out.push(Variable {
            name: name.to_owned(),
            description: doc.to_owned(),
            causality: "output",
            variability: "continuous",
            initial: Some("calculated"),
            start: None,
            unit: "J".to_owned(),
            derivative: None,
        });
    }
    for c in &model.coordinates {
        out.push(Variable {
            name: format!("tau.{}", c.name.text),
            description: format!(
                "generalized force on {} (inputs, applied forces, dissipation)",
                c.name.text
            ),
            causality: "output",
            variability: "continuous",
            initial: Some("calculated"),
            start: None,
            unit: String::new(),
            derivative: None,
        });
    }
    out
}

fn model_description(model: &ModelFile, refs: &References, guid: &str) -> String {
    let id = &model.id;
    let variables = variables(model);
    debug_assert_eq!(variables.len(), refs.end);
    let sources = format!(
        "    <SourceFiles>\n      <File name=\"{id}.c\"/>\n      <File name=\"fmu.c\"/>\n    </SourceFiles>\n"
    );
    let capabilities = "canNotUseMemoryManagementFunctions=\"false\" canGetAndSetFMUstate=\"false\" \
         canSerializeFMUstate=\"false\" providesDirectionalDerivative=\"false\"";
    let mut out = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <fmiModelDescription fmiVersion=\"2.0\" modelName=\"{id}\" guid=\"{guid}\" \
         description=\"{}\" generationTool=\"crane-lagrange {}\" \
         variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n\
         \x20 <ModelExchange modelIdentifier=\"{id}\" {capabilities}>\n{sources}  </ModelExchange>\n\
         \x20 <CoSimulation modelIdentifier=\"{id}\" canHandleVariableCommunicationStepSize=\"true\" \
         canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" {capabilities}>\n{sources}  </CoSimulation>\n",
        attribute(&format!("{}. Source: {}", model.title, model.source)),
        attribute(env!("CARGO_PKG_VERSION")),
    );
    let mut units: Vec<&str> = variables
        .iter()
        .map(|v| v.unit.as_str())
        .filter(|u| !u.is_empty())
        .collect();
    units.sort();
    units.dedup();
    if !units.is_empty() {
        out.push_str("  <UnitDefinitions>\n");
        for unit in units {
            out.push_str(&format!("    <Unit name=\"{}\"/>\n", attribute(unit)));
        }
        out.push_str("  </UnitDefinitions>\n");
    }
    out.push_str(&format!(
        "  <DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"{}\"/>\n",
        10.0 * COSIMULATION_STEP
    ));
    out.push_str("  <ModelVariables>\n");
    for (vr, v) in variables.iter().enumerate() {
        out.push_str(&format!(
            "    <!-- {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{vr}\" description=\"{}\" causality=\"{}\" variability=\"{}\"{}>\n      <Real{}{}{}/>\n    </ScalarVariable>\n",
            vr + 1,
            attribute(&v.name),
            attribute(&v.description),
            v.causality,
            v.variability,
            v.initial
                .map_or_else(String::new, |i| format!(" initial=\"{i}\"")),
            v.start
                .map_or_else(String::new, |s| format!(" start=\"{s:?}\"")),
            if v.unit.is_empty() {
                String::new()
            } else {
                format!(" unit=\"{}\"", attribute(&v.unit))
            },
            v.derivative
                .map_or_else(String::new, |d| format!(" derivative=\"{d}\"")),
        ));
    }
    out.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let list = |out: &mut String, tag: &str, pick: &dyn Fn(&Variable) -> bool| {
        let indices: Vec<usize> = (0..variables.len())
            .filter(|&k| pick(&variables[k]))
            .collect();
        if indices.is_empty() {
            return;
        }
        out.push_str(&format!("    <{tag}>\n"));
        for k in indices {
            out.push_str(&format!("      <Unknown index=\"{}\"/>\n", k + 1));
        }
        out.push_str(&format!("    </{tag}>\n"));
    };
    list(&mut out, "Outputs", &|v| v.causality == "output");
    list(&mut out, "Derivatives", &|v| v.derivative.is_some());
    list(&mut out, "InitialUnknowns", &|v| {
        v.initial == Some("calculated") && (v.causality == "output" || v.derivative.is_some())
    });
    out.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::{attribute, guid, start};

    #[test]
    fn attributes_carry_no_markup() {
        assert_eq!(
            attribute("a<b & \"c\"\n'd'>"),
            "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;"
        );
    }

    #[test]
    fn starts_lie_inside_the_domain() {
        assert_eq!(start(None, None), 0.0);
        assert_eq!(start(Some(0.0), None), 1.0);
        assert_eq!(start(Some(-1.0), Some(1.0)), 0.0);
        assert_eq!(start(Some(1.0), Some(3.0)), 2.0);
        assert_eq!(start(None, Some(-2.0)), -3.0);
    }

    #[test]
    fn guids_are_stable_and_tell_models_apart() {
        assert_eq!(guid(&["a"]), guid(&["a"]));
        assert_ne!(guid(&["a"]), guid(&["b"]));
        assert_eq!(guid(&["a"]).len(), 38);
    }
}
