//! Bad macro input gives a compile error with the model file's line and column; the
//! expected messages are checked in next to each case (`TRYBUILD=overwrite` refreshes them).

#[test]
fn bad_models_do_not_compile() {
    trybuild::TestCases::new().compile_fail("tests/compile_fail/*.rs");
}
