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
    let s = alg.sin(&a);
    let c = alg.cos(&a);
    let s2 = alg.mul(&s, &s).unwrap();
    let c2 = alg.mul(&c, &c).unwrap();
    let sum = s2.add(&c2);
    assert_eq!(sum, Poly::int(1));
    // (sin a cos b)^2 + (cos a cos b)^2 + sin(b)^2 = 1
    let sb = alg.sin(&b);
    let cb = alg.cos(&b);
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
    let s = alg.sin(&na);
    let expected = alg.sin(&a).scale(&-Coef::one());
    assert_eq!(s, expected);
    assert_eq!(alg.cos(&na), alg.cos(&a));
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
    let expected = alg
        .mul(&a2, &b)
        .unwrap()
        .scale(&Coef::from_integer(3.into()));
    assert_eq!(d, expected);
    // d/da sin(a)^2 = 2 sin a cos a
    let s = alg.sin(&a);
    let s2 = alg.mul(&s, &s).unwrap();
    let d = alg.diff(&s2, SymId(0)).unwrap();
    let c = alg.cos(&a);
    let expected = alg
        .mul(&s, &c)
        .unwrap()
        .scale(&Coef::from_integer(2.into()));
    assert_eq!(d, expected);
    // d/da sqrt(a) = 1/(2 sqrt(a)), and sqrt(a)^2 = a
    let r = alg.sqrt(&a).unwrap();
    assert_eq!(alg.mul(&r, &r).unwrap(), a);
    let d = alg.diff(&r, SymId(0)).unwrap();
    let expected = alg.recip(&r).unwrap().scale(&Coef::new(1.into(), 2.into()));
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
    let mut small = Algebra::with_term_limit(50);
    let (_, x) = small.symbol("x", SymKind::Coordinate(0));
    let (_, y) = small.symbol("y", SymKind::Coordinate(1));
    let sum = x.add(&y).add(&Poly::int(1));
    // (x + y + 1)^12 has 91 terms
    assert_eq!(small.powi(&sum, 12), Err(AlgebraError::TooManyTerms(50)));
    assert!(alg.powi(&a.add(&b), 12).is_ok());
}
