use super::*;

fn setup() -> (Algebra, Poly, Poly) {
    let mut alg = Algebra::new();
    let (_, a) = alg.symbol("a", SymKind::Coordinate(0));
    let (_, b) = alg.symbol("b", SymKind::Coordinate(1));
    (alg, a, b)
}

#[test]
fn pythagoras_cancels() {
    let (mut alg, a, b) = setup();
    let s = alg.sin(&a).unwrap();
    let c = alg.cos(&a).unwrap();
    let s2 = alg.mul(&s, &s).unwrap();
    let c2 = alg.mul(&c, &c).unwrap();
    let sum = s2.add(&c2);
    assert_eq!(sum, Poly::int(1));
    // (sin a cos b)^2 + (cos a cos b)^2 + sin(b)^2 = 1
    let sb = alg.sin(&b).unwrap();
    let cb = alg.cos(&b).unwrap();
    let x = alg.mul(&s, &cb).unwrap();
    let y = alg.mul(&c, &cb).unwrap();
    let x2 = alg.powi(&x, 2).unwrap();
    let y2 = alg.powi(&y, 2).unwrap();
    let z2 = alg.powi(&sb, 2).unwrap();
    assert_eq!(x2.add(&y2).add(&z2), Poly::int(1));
}

#[test]
fn sign_normal_form() {
    let (mut alg, a, _) = setup();
    let na = a.scale(&-Coef::one());
    let s = alg.sin(&na).unwrap();
    let expected = alg.sin(&a).unwrap().scale(&-Coef::one());
    assert_eq!(s, expected);
    assert_eq!(alg.cos(&na).unwrap(), alg.cos(&a).unwrap());
}

#[test]
fn derivatives() {
    let (mut alg, a, b) = setup();
    let SymKind::Coordinate(_) = alg.sym(SymId(0)).kind.clone() else {
        panic!()
    };
    // d/da (a^3 b) = 3 a^2 b
    let a3 = alg.powi(&a, 3).unwrap();
    let p = alg.mul(&a3, &b).unwrap();
    let d = alg.diff(&p, SymId(0)).unwrap();
    let a2 = alg.powi(&a, 2).unwrap();
    let expected = alg.mul(&a2, &b).unwrap().scale(&Coef::from(3));
    assert_eq!(d, expected);
    // d/da sin(a)^2 = 2 sin a cos a
    let s = alg.sin(&a).unwrap();
    let s2 = alg.mul(&s, &s).unwrap();
    let d = alg.diff(&s2, SymId(0)).unwrap();
    let c = alg.cos(&a).unwrap();
    let expected = alg.mul(&s, &c).unwrap().scale(&Coef::from(2));
    assert_eq!(d, expected);
    // d/da sqrt(a) = 1/(2 sqrt(a)), and sqrt(a)^2 = a
    let r = alg.sqrt(&a).unwrap();
    assert_eq!(alg.mul(&r, &r).unwrap(), a);
    let d = alg.diff(&r, SymId(0)).unwrap();
    let expected = alg.recip(&r).unwrap().scale(&super::ratio(1, 2));
    assert_eq!(d, expected);
    // d/da 1/(a + b) = -1/(a + b)^2
    let sum = a.add(&b);
    let inv = alg.recip(&sum).unwrap();
    let d = alg.diff(&inv, SymId(0)).unwrap();
    let expected = alg.powi(&inv, 2).unwrap().scale(&-Coef::one());
    assert_eq!(d, expected);
}

#[test]
fn limits_are_errors() {
    let (mut alg, a, b) = setup();
    assert_eq!(alg.recip(&Poly::zero()), Err(AlgebraError::DivisionByZero));
    assert_eq!(alg.powi(&a, 1000), Err(AlgebraError::ExponentTooLarge));
    let mut small = Algebra::with_budget(Budget::new(100, std::time::Duration::from_secs(60)));
    let (_, x) = small.symbol("x", SymKind::Coordinate(0));
    let (_, y) = small.symbol("y", SymKind::Coordinate(1));
    let sum = x.add(&y).add(&Poly::int(1));
    // (x + y + 1)^12 takes far more than 100 term products
    assert_eq!(small.powi(&sum, 12), Err(AlgebraError::TooMuchWork(100)));
    assert!(alg.powi(&a.add(&b), 12).is_ok());
}

#[test]
fn exponents_never_wrap() {
    let (mut alg, a, _) = setup();
    // a^(64^2) is the most one monomial may hold; one more power is refused, where an
    // i32 exponent would have wrapped after a few more
    let p = alg.powi(&a, 64).unwrap();
    let p = alg.powi(&p, 64).unwrap();
    assert_eq!(p.terms()[0].0.factors()[0].1, MAX_POWER);
    assert_eq!(alg.powi(&p, 2), Err(AlgebraError::ExponentTooLarge));
    assert_eq!(alg.mul(&p, &a), Err(AlgebraError::ExponentTooLarge));
    let inverse = alg.recip(&p).unwrap();
    assert_eq!(
        alg.mul(&inverse, &inverse),
        Err(AlgebraError::ExponentTooLarge)
    );
}

#[test]
fn coefficients_stay_exact_or_are_refused() {
    let (mut alg, a, _) = setup();
    let huge = Poly::constant(Coef::from(dashu_int::IBig::from(10).pow(300)));
    // 1e300^2 is exact, 1e300^64 is refused
    let square = alg.mul(&huge, &huge).unwrap();
    assert_eq!(
        square.as_constant().unwrap().numerator().to_string().len(),
        601
    );
    let product = alg.mul(&square, &a).unwrap();
    assert!(alg.powi(&product, 64).is_err());
    assert_eq!(alg.powi(&huge, 64), Err(AlgebraError::CoefficientTooLarge));
}

#[test]
fn nesting_is_bounded() {
    let (mut alg, a, _) = setup();
    let mut p = a;
    let mut result = Ok(());
    for _ in 0..2 * MAX_NESTING {
        match alg.sin(&p) {
            Ok(s) => p = s,
            Err(e) => {
                result = Err(e);
                break;
            }
        }
    }
    assert_eq!(result, Err(AlgebraError::NestedTooDeep));
}

#[test]
fn evaluation_matches_the_polynomial() {
    let (mut alg, a, b) = setup();
    // sin(a)^2 + cos(a)^2 b / (a + b) at a = 0.3, b = 2
    let s = alg.sin(&a).unwrap();
    let c = alg.cos(&a).unwrap();
    let s2 = alg.mul(&s, &s).unwrap();
    let c2 = alg.mul(&c, &c).unwrap();
    let c2b = alg.mul(&c2, &b).unwrap();
    let num = s2.add(&c2b);
    let inverse = alg.recip(&a.add(&b)).unwrap();
    let p = alg.mul(&num, &inverse).unwrap();
    let value = Evaluator::new(&alg, vec![0.3, 2.0]).poly(&p);
    let expected = (0.3f64.sin().powi(2) + 0.3f64.cos().powi(2) * 2.0) / 2.3;
    assert!((value - expected).abs() < 1e-15, "{value} vs {expected}");
}
