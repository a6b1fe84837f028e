//! Command lines are user input: whatever the arguments, `crane` answers with exit status 0,
//! 1 or 2 and a message, within a minute, and never panics. Deterministic random command
//! lines drawn from the commands, their flags, model ids, parameter and input names, and
//! hostile values (huge, tiny, non-finite, malformed, empty, paths that are not files).

mod common;
use common::crane;
use crane_models::generated::MODELS;
use crane_tests::sampling::Uniform;

/// One of `items`, uniformly.
fn pick<'a>(rng: &mut Uniform, items: &[&'a str]) -> &'a str {
    items[rng.below(items.len())]
}

const COMMANDS: &[&str] = &[
    "list",
    "show",
    "eval",
    "linearize",
    "simulate",
    "optimize",
    "sweep",
    "laws",
    "fmu",
    "help",
    "bogus",
];
const FLAGS: &[&str] = &[
    "--q",
    "--qd",
    "--u",
    "--param",
    "--json",
    "--out",
    "--markdown",
    "--shard",
    "--jobs",
    "--help",
    "-h",
    "--",
    "--x",
];
const VALUES: &[&str] = &[
    "0",
    "1",
    "-1",
    "0.5,-0.5",
    "1e308",
    "-1e308",
    "1e-320",
    "nan",
    "inf",
    "-inf",
    "",
    ",",
    "1,,2",
    "0,0,0,0",
    "0,0,0,0,0,0,0",
    "1e200,0,0,0",
    "0,0,1.6,0",
    "3.2,0",
    "m=1e300",
    "g=-9.81",
    "L=0",
    "R=1e200",
    "m_p=0",
    "x=1",
    "F_x=1e300",
    "tau_w=nan",
    "NAME=1",
    "=",
    "a=b",
    "1/2",
    "0/4",
    "3/2",
    "1/0",
    "x/y",
    "99999999999999999999",
    "/dev/null",
    "/dev/zero",
    "/nonexistent/scenario.toml",
    ".",
    "\u{202e}",
    "-",
    "--q",
];

/// A random command line of up to eight words after the command.
fn command_line(rng: &mut Uniform, ids: &[&str]) -> Vec<String> {
    let mut args = vec![pick(rng, COMMANDS).to_owned()];
    if rng.below(4) > 0 {
        args.push(pick(rng, ids).to_owned());
    }
    for _ in 0..rng.below(8) {
        let word = match rng.below(3) {
            0 => pick(rng, FLAGS),
            1 => pick(rng, VALUES),
            _ => pick(rng, ids),
        };
        args.push(word.to_owned());
    }
    args
}

#[test]
fn random_command_lines_exit_with_a_status_and_never_panic() {
    let ids: Vec<&str> = MODELS.iter().map(|m| m.id()).collect();
    let mut rng = Uniform(0x2545_f491_4f6c_dd1d);
    let mut seen = [0usize; 3];
    for case in 0..600 {
        let args = command_line(&mut rng, &ids);
        let words: Vec<&str> = args.iter().map(String::as_str).collect();
        let run = crane(&words);
        assert!(
            (0..=2).contains(&run.code),
            "case {case}: `crane {}` exited {}:\n{}",
            words.join(" "),
            run.code,
            run.stderr
        );
        assert!(
            !run.stderr.contains("panicked"),
            "case {case}: `crane {}` panicked:\n{}",
            words.join(" "),
            run.stderr
        );
        if run.code == 2 {
            assert!(
                !run.stderr.trim().is_empty(),
                "case {case}: an error says why"
            );
        }
        seen[run.code as usize] += 1;
    }
    // the command lines must reach both successes and refusals, or the test says nothing
    assert!(seen[0] > 20 && seen[2] > 100, "{seen:?}");
}
