//! Sweep files: their diagnostics, the values each run takes, and the rows against runs made
//! without the sweep's machinery (the scenario's text edited by hand, the problem's parameters
//! set directly).

use crane_sim::scenario::parse_scenario;
use crane_sim::sweep::plan::{self, Shard};
use crane_sim::sweep::read::{Sweep, Variation, parse_sweep};
use crane_sim::sweep::record::{Cell, CellKind, Column};
use crane_sim::sweep::report::{self, Statistics};
use crane_sim::sweep::run::{Table, run};
use std::path::PathBuf;

const SCENARIO: &str = "../scenarios/pendulum_moving_attachment_egeland_damping.toml";

fn root() -> PathBuf {
    crane_tests::workspace_root()
}

/// A sweep file's text read as if it sat in crane-sim/ (so `../scenarios/...` is the repository's).
fn sweep(text: &str) -> Sweep {
    let path = root().join("crane-sim/inline-sweep.toml");
    parse_sweep(&path.display().to_string(), text).unwrap_or_else(|d| panic!("{d}"))
}

#[test]
fn bad_sweep_files_get_their_recorded_diagnostics() {
    // each tests/bad-sweeps/<name>.toml sits next to <name>.txt, the diagnostic it must give;
    // UPDATE_SNAPSHOTS=1 rewrites them
    let dir = root().join("crane-sim/tests/bad-sweeps");
    let update = std::env::var_os("UPDATE_SNAPSHOTS").is_some();
    let mut entries: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    entries.sort();
    assert!(entries.len() >= 20, "{} bad sweeps", entries.len());
    for path in &entries {
        // shown relative to crane-sim/, the tests' working directory, as a user would type it
        let shown = format!(
            "tests/bad-sweeps/{}",
            path.file_name().unwrap().to_string_lossy()
        );
        let text = std::fs::read_to_string(path).unwrap();
        let message = match parse_sweep(&shown, &text) {
            Ok(_) => panic!("{shown} was accepted"),
            Err(d) => d.to_string() + "\n",
        };
        assert!(message.starts_with(&format!("{shown}:")), "{message}");
        let snapshot = path.with_extension("txt");
        if update {
            std::fs::write(&snapshot, &message).unwrap();
        }
        let expected = std::fs::read_to_string(&snapshot).unwrap_or_default();
        assert_eq!(message, expected, "{shown}");
    }
}

#[test]
fn runs_walk_the_grid_with_the_same_draws_at_every_point() {
    let s = sweep(&format!(
        "title = \"t\"\nscenario = \"{SCENARIO}\"\nseed = 7\ndraws = 3\n[vary]\n\
         \"controller.gains.zeta\" = {{ values = [0.1, 0.3] }}\n\
         \"initial.q.theta\" = {{ uniform = [0.05, 0.15] }}\n\
         \"parameters.L\" = {{ linspace = [1.0, 2.0, 3] }}\n"
    ));
    assert_eq!(plan::run_count(&s), 2 * 3 * 3);
    let values: Vec<Vec<f64>> = (0..18).map(|k| plan::values(&s, k)).collect();
    for (k, v) in values.iter().enumerate() {
        let (point, draw) = (k / 3, k % 3);
        assert_eq!(v[0], [0.1, 0.3][point / 3], "run {k}");
        assert_eq!(v[2], [1.0, 1.5, 2.0][point % 3], "run {k}");
        assert!((0.05..=0.15).contains(&v[1]), "run {k}: {}", v[1]);
        // common random numbers: draw k is the same crane at every grid point
        assert_eq!(v[1], values[draw][1], "run {k}");
    }
    assert_ne!(values[0][1], values[1][1]);
    // a run's values depend on its index and the seed alone
    assert_eq!(plan::values(&s, 17), values[17]);
    let reseeded = sweep(&format!(
        "title = \"t\"\nscenario = \"{SCENARIO}\"\nseed = 8\ndraws = 3\n[vary]\n\
         \"initial.q.theta\" = {{ uniform = [0.05, 0.15] }}\n"
    ));
    assert_ne!(plan::values(&reseeded, 0)[0], values[0][1]);
}

#[test]
fn draws_follow_their_laws() {
    let n = 40_000;
    let s = sweep(&format!(
        "title = \"t\"\nscenario = \"{SCENARIO}\"\nseed = 1\ndraws = {n}\n[vary]\n\
         \"initial.q.theta\" = {{ uniform = [-1.0, 3.0] }}\n\
         \"controller.gains.zeta\" = {{ normal = [1.0, 2.0] }}\n"
    ));
    let draws: Vec<Vec<f64>> = (0..n).map(|k| plan::values(&s, k)).collect();
    let moments = |i: usize| {
        let mean = draws.iter().map(|v| v[i]).sum::<f64>() / n as f64;
        let var = draws.iter().map(|v| (v[i] - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        (mean, var)
    };
    // uniform on [-1, 3]: mean 1, variance 4²/12; normal(1, 2): mean 1, variance 4. Bounds of
    // 5 standard errors (the variance's from the fourth moment)
    let (mean, var) = moments(0);
    let se = (16.0 / 12.0 / n as f64).sqrt();
    assert!((mean - 1.0).abs() < 5.0 * se, "uniform mean {mean}");
    assert!(
        (var - 16.0 / 12.0).abs() < 5.0 * (0.8_f64 * (16.0f64 / 12.0).powi(2) / n as f64).sqrt(),
        "uniform variance {var}"
    );
    assert!(draws.iter().all(|v| (-1.0..=3.0).contains(&v[0])));
    let (mean, var) = moments(1);
    assert!(
        (mean - 1.0).abs() < 5.0 * (4.0 / n as f64).sqrt(),
        "normal mean {mean}"
    );
    assert!(
        (var - 4.0).abs() < 5.0 * (2.0 * 16.0 / n as f64).sqrt(),
        "normal variance {var}"
    );
    // the share within one standard deviation of a normal is 68.27 %
    let within = draws.iter().filter(|v| (v[1] - 1.0).abs() < 2.0).count() as f64 / n as f64;
    assert!((within - 0.6827).abs() < 0.012, "{within}");
}

#[test]
fn a_relative_spread_is_around_the_file_value_or_the_model_default() {
    let s = sweep(&format!(
        "title = \"t\"\nscenario = \"{SCENARIO}\"\n[vary]\n\
         \"parameters.m\" = {{ relative = 0.2 }}\n\
         \"controller.gains.zeta\" = {{ relative = 0.5 }}\n"
    ));
    // the scenario sets no m: the model file's 1 kg; it sets zeta = 0.2
    assert_eq!(
        s.variables[0].variation,
        Variation::Uniform {
            low: 0.8,
            high: 1.2
        }
    );
    assert_eq!(
        s.variables[1].variation,
        Variation::Uniform {
            low: 0.1,
            high: 0.30000000000000004
        }
    );
}

/// The scenario's text with zeta and theta(0) replaced by hand: the run the sweep's row must match.
fn by_hand(zeta: f64, theta: f64) -> crane_sim::metrics::Summary {
    let path = root().join("scenarios/pendulum_moving_attachment_egeland_damping.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let edited = text
        .replace(
            "q = { theta = 0.1 }",
            &format!("q = {{ theta = {theta:?} }}"),
        )
        .replace(
            "gains = { zeta = 0.2 }",
            &format!("gains = {{ zeta = {zeta:?} }}"),
        );
    assert_ne!(edited, text);
    let scenario = parse_scenario("by-hand.toml", &edited).unwrap();
    let mut law = scenario.law().unwrap();
    let trajectory = crane_sim::simulate::simulate(
        scenario.model.id(),
        &scenario.setup,
        law.as_mut(),
        &mut |_| {},
    )
    .unwrap();
    crane_sim::metrics::summary(&scenario, &trajectory)
}

fn cell<'t>(table: &'t Table, row: usize, name: &str) -> &'t Cell {
    let k = table
        .columns
        .iter()
        .position(|c| c.name == name)
        .unwrap_or_else(|| panic!("no {name}"));
    &table.rows[row][k]
}

fn number(table: &Table, row: usize, name: &str) -> Option<f64> {
    match cell(table, row, name) {
        Cell::Number(v) => *v,
        other => panic!("{name}: {other:?}"),
    }
}

#[test]
fn rows_are_the_runs_made_by_hand_and_parts_make_the_whole() {
    let s = sweep(&format!(
        "title = \"t\"\nscenario = \"{SCENARIO}\"\nseed = 3\ndraws = 2\n[vary]\n\
         \"controller.gains.zeta\" = {{ values = [0.1, 0.4] }}\n\
         \"initial.q.theta\" = {{ uniform = [0.05, 0.15] }}\n"
    ));
    let whole = run(&s, 0..4, Some(2), &|| {}).unwrap();
    assert_eq!(whole.rows.len(), 4);
    for k in 0..4 {
        let v = plan::values(&s, k);
        assert_eq!(cell(&whole, k, "run"), &Cell::Integer(Some(k as i64)));
        assert_eq!(number(&whole, k, "controller.gains.zeta"), Some(v[0]));
        assert_eq!(number(&whole, k, "initial.q.theta"), Some(v[1]));
        let expected = by_hand(v[0], v[1]);
        assert_eq!(cell(&whole, k, "completed"), &Cell::Flag(Some(true)));
        assert_eq!(cell(&whole, k, "error"), &Cell::Text(None));
        let theta = &expected.coordinates["theta"];
        assert_eq!(number(&whole, k, "theta.peak_abs"), theta.peak_abs);
        assert_eq!(number(&whole, k, "theta.final"), theta.last);
        assert_eq!(
            number(&whole, k, "theta.settling_time"),
            theta.settling_time
        );
        for (c, claim) in expected.claims.iter().enumerate() {
            assert_eq!(
                number(&whole, k, &format!("claim{}.ours", c + 1)),
                claim.ours
            );
            assert_eq!(
                cell(&whole, k, &format!("claim{}.holds", c + 1)),
                &Cell::Flag(Some(claim.holds))
            );
        }
        let held = expected.claims.iter().filter(|c| c.holds).count() as i64;
        assert_eq!(cell(&whole, k, "claims_held"), &Cell::Integer(Some(held)));
    }
    // the peak swing is the larger initial angle's: the rows differ as the runs do
    assert_ne!(
        number(&whole, 0, "theta.peak_abs"),
        number(&whole, 1, "theta.peak_abs")
    );
    let mut parts = Vec::new();
    for i in 1..=3 {
        let part = run(&s, Shard::new(i, 3).unwrap().runs(4), Some(1), &|| {}).unwrap();
        assert_eq!(part.columns, whole.columns);
        parts.extend(part.rows);
    }
    assert_eq!(parts, whole.rows);
    assert!(run(&s, 3..5, None, &|| {}).is_err());
}

#[test]
fn a_run_its_values_make_invalid_is_a_row_saying_why() {
    // theta(0) drawn around 3 rad: some draws lie outside the model's domain |theta| < pi
    let s = sweep(&format!(
        "title = \"t\"\nscenario = \"{SCENARIO}\"\ndraws = 12\n[vary]\n\"initial.q.theta\" = {{ normal = [3.0, 0.3] }}\n"
    ));
    let all = run(&s, 0..12, None, &|| {}).unwrap();
    let theta = |k: usize| plan::values(&s, k)[0];
    let outside = (0..12)
        .find(|&k| theta(k).abs() >= std::f64::consts::PI)
        .expect("a draw beyond pi");
    let inside = (0..12)
        .find(|&k| theta(k).abs() < std::f64::consts::PI)
        .expect("a draw within pi");
    let table = Table {
        columns: all.columns.clone(),
        rows: vec![all.rows[inside].clone(), all.rows[outside].clone()],
    };
    assert_eq!(cell(&table, 0, "completed"), &Cell::Flag(Some(true)));
    assert_eq!(cell(&table, 1, "completed"), &Cell::Flag(Some(false)));
    match cell(&table, 1, "error") {
        Cell::Text(Some(why)) => assert!(why.contains("domain"), "{why}"),
        other => panic!("{other:?}"),
    }
    let k = table
        .columns
        .iter()
        .position(|c| c.name == "end_time")
        .unwrap();
    for (cell, column) in table.rows[1][k..].iter().zip(&table.columns[k..]) {
        let empty = matches!(
            cell,
            Cell::Number(None) | Cell::Flag(None) | Cell::Integer(None) | Cell::Text(None)
        );
        assert!(empty, "{}: {cell:?}", column.name);
    }
    // the CSV reads back to the same cells: numbers to the bit, empty cells empty
    let text = report::csv(&table).unwrap();
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = reader
        .headers()
        .unwrap()
        .iter()
        .map(str::to_owned)
        .collect();
    assert_eq!(
        header,
        table
            .columns
            .iter()
            .map(|c| c.name.clone())
            .collect::<Vec<_>>()
    );
    for (record, row) in reader.records().zip(&table.rows) {
        let record = record.unwrap();
        for ((field, cell), column) in record.iter().zip(row).zip(&table.columns) {
            let back = match column.kind {
                CellKind::Number => {
                    Cell::Number((!field.is_empty()).then(|| field.parse().unwrap()))
                }
                CellKind::Integer => {
                    Cell::Integer((!field.is_empty()).then(|| field.parse().unwrap()))
                }
                CellKind::Flag => Cell::Flag((!field.is_empty()).then(|| field.parse().unwrap())),
                CellKind::Text => Cell::Text((!field.is_empty()).then(|| field.to_owned())),
            };
            assert_eq!(&back, cell, "{}", column.name);
        }
    }
}

#[test]
fn statistics_are_order_statistics_interpolated() {
    let column = |name: &str, kind| Column {
        name: name.into(),
        kind,
        doc: String::new(),
    };
    let table = Table {
        columns: vec![
            column("x", CellKind::Number),
            column("ok", CellKind::Flag),
            column("why", CellKind::Text),
        ],
        rows: [
            (Some(4.0), Some(true)),
            (None, Some(false)),
            (Some(1.0), Some(true)),
            (Some(3.0), None),
            (Some(2.0), Some(true)),
        ]
        .into_iter()
        .map(|(x, ok)| {
            vec![
                Cell::Number(x),
                Cell::Flag(ok),
                Cell::Text(x.is_none().then(|| "no".into())),
            ]
        })
        .collect(),
    };
    // sorted 1, 2, 3, 4: the q-quantile is at position 3q, between order statistics
    let Statistics::Numbers {
        count,
        min,
        p05,
        median,
        p95,
        max,
        mean,
    } = report::statistics(&table, 0)
    else {
        panic!("a column of numbers");
    };
    assert_eq!(
        (count, min, median, max, mean),
        (4, Some(1.0), Some(2.5), Some(4.0), Some(2.5))
    );
    assert!(
        (p05.unwrap() - 1.15).abs() < 1e-12 && (p95.unwrap() - 3.85).abs() < 1e-12,
        "{p05:?} {p95:?}"
    );
    assert_eq!(
        report::statistics(&table, 1),
        Statistics::Flags {
            count: 4,
            true_count: 3
        }
    );
    assert_eq!(
        report::statistics(&table, 2),
        Statistics::Texts { count: 1 }
    );
}

#[test]
fn a_problem_sweep_solves_each_problem_as_optimize_does() {
    let s = sweep(
        "title = \"t\"\nproblem = \"../ocp/overhead_crane_3d_laus_move.toml\"\n[vary]\n\
         \"parameters.m_p\" = { values = [120.0, 200.0] }\n",
    );
    let table = run(&s, 0..2, None, &|| {}).unwrap();
    let base =
        crane_ocp::read_problem(&root().join("ocp/overhead_crane_3d_laus_move.toml")).unwrap();
    let m_p = base
        .model
        .parameters()
        .iter()
        .position(|p| p.name == "m_p")
        .unwrap();
    for (k, mass) in [120.0, 200.0].into_iter().enumerate() {
        let mut problem = base.clone();
        problem.parameters[m_p] = mass;
        let solution = crane_ocp::optimize(&problem).unwrap();
        assert_eq!(
            cell(&table, k, "completed"),
            &Cell::Flag(Some(solution.converged()))
        );
        assert_eq!(number(&table, k, "cost"), Some(solution.cost()));
        let x_end = solution.q.last().unwrap()[0];
        assert_eq!(number(&table, k, "x.final"), Some(x_end));
    }
    assert_ne!(number(&table, 0, "cost"), number(&table, 1, "cost"));
}
