//! The nine crane models written against symplex's API, the way its user would: positions
//! of the bodies as symbolic expressions, velocities by `total_time_derivative`, T and V
//! from them. Each follows the model file of the same name under `models/` (same
//! coordinates, parameters in the same order, same bodies), so that the two derivations
//! must agree to rounding.

use symplex::dynamics::{GeneralizedCoordinate, total_time_derivative};
use symplex::prelude::*;

/// One model: its coordinates with their velocities, its parameters in the model file's
/// order, and its energies.
pub struct Spec {
    pub q: Vec<Ex>,
    pub qd: Vec<Ex>,
    pub params: Vec<Ex>,
    pub kinetic: Ex,
    pub potential: Ex,
}

type V3 = [Ex; 3];
type M3 = [[Ex; 3]; 3];

/// Coordinates q, their velocities and accelerations (`total_time_derivative` needs all three).
struct Coords {
    q: Vec<Ex>,
    qd: Vec<Ex>,
    qdd: Vec<Ex>,
}

impl Coords {
    fn new(ctx: &Context, names: &[&str]) -> Coords {
        Coords {
            q: names.iter().map(|n| ctx.symbol(n)).collect(),
            qd: names
                .iter()
                .map(|n| ctx.symbol(&format!("{n}_dot")))
                .collect(),
            qdd: names
                .iter()
                .map(|n| ctx.symbol(&format!("{n}_ddot")))
                .collect(),
        }
    }

    fn dt(&self, e: &Ex) -> Ex {
        let coords: Vec<GeneralizedCoordinate<'_>> = (0..self.q.len())
            .map(|i| GeneralizedCoordinate {
                q: &self.q[i],
                q_dot: &self.qd[i],
                q_ddot: &self.qdd[i],
            })
            .collect();
        total_time_derivative(e, &coords)
    }

    fn dt3(&self, v: &V3) -> V3 {
        [self.dt(&v[0]), self.dt(&v[1]), self.dt(&v[2])]
    }

    fn spec(self, params: Vec<Ex>, kinetic: Ex, potential: Ex) -> Spec {
        Spec {
            q: self.q,
            qd: self.qd,
            params,
            kinetic,
            potential,
        }
    }
}

fn params(ctx: &Context, names: &[&str]) -> Vec<Ex> {
    names.iter().map(|n| ctx.symbol(n)).collect()
}

fn half(ctx: &Context) -> Ex {
    ctx.rational(1, 2)
}

fn add(a: &V3, b: &V3) -> V3 {
    [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]]
}

fn scale(s: &Ex, v: &V3) -> V3 {
    [s * &v[0], s * &v[1], s * &v[2]]
}

fn inner(a: &V3, b: &V3) -> Ex {
    &(&(&a[0] * &b[0]) + &(&a[1] * &b[1])) + &(&a[2] * &b[2])
}

fn norm2(v: &V3) -> Ex {
    inner(v, v)
}

fn mat_vec(m: &M3, v: &V3) -> V3 {
    [inner(&m[0], v), inner(&m[1], v), inner(&m[2], v)]
}

fn mat_mul(a: &M3, b: &M3) -> M3 {
    let col = |j: usize| [b[0][j].clone(), b[1][j].clone(), b[2][j].clone()];
    let row = |i: usize| {
        [
            inner(&a[i], &col(0)),
            inner(&a[i], &col(1)),
            inner(&a[i], &col(2)),
        ]
    };
    [row(0), row(1), row(2)]
}

fn transpose(m: &M3) -> M3 {
    let col = |j: usize| [m[0][j].clone(), m[1][j].clone(), m[2][j].clone()];
    [col(0), col(1), col(2)]
}

fn rx(ctx: &Context, a: &Ex) -> M3 {
    let (s, c, o, z) = (a.sin(), a.cos(), ctx.int(1), ctx.int(0));
    [
        [o, z.clone(), z.clone()],
        [z.clone(), c.clone(), -&s],
        [z, s, c],
    ]
}

fn ry(ctx: &Context, a: &Ex) -> M3 {
    let (s, c, o, z) = (a.sin(), a.cos(), ctx.int(1), ctx.int(0));
    [
        [c.clone(), z.clone(), s.clone()],
        [z.clone(), o, z.clone()],
        [-&s, z, c],
    ]
}

fn rz(ctx: &Context, a: &Ex) -> M3 {
    let (s, c, o, z) = (a.sin(), a.cos(), ctx.int(1), ctx.int(0));
    [
        [c.clone(), -&s, z.clone()],
        [s, c, z.clone()],
        [z.clone(), z, o],
    ]
}

fn vec3(a: Ex, b: Ex, c: Ex) -> V3 {
    [a, b, c]
}

/// A model's builder: T and V of one model in a context.
pub type Builder = fn(&Context) -> Spec;

/// Every model, in the order of the files under `models/`.
pub const ALL: [(&str, Builder); 9] = [
    ("bifilar_crane_payload", bifilar_crane_payload),
    ("double_pendulum_crane", double_pendulum_crane),
    ("knuckle_boom_crane", knuckle_boom_crane),
    ("overhead_crane_3d", overhead_crane_3d),
    ("pendulum_moving_attachment", pendulum_moving_attachment),
    ("pendulum_varying_rope", pendulum_varying_rope),
    ("simple_pendulum", simple_pendulum),
    ("spherical_pendulum", spherical_pendulum),
    (
        "spherical_pendulum_moving_attachment",
        spherical_pendulum_moving_attachment,
    ),
];

fn simple_pendulum(ctx: &Context) -> Spec {
    let c = Coords::new(ctx, &["theta"]);
    let p = params(ctx, &["m", "L", "g"]);
    let [m, l, g] = [&p[0], &p[1], &p[2]];
    let th = &c.q[0];
    let r = vec3(-(l * &th.sin()), ctx.int(0), -(l * &th.cos()));
    let t = &(&half(ctx) * m) * &norm2(&c.dt3(&r));
    let v = &(m * g) * &(l + &r[2]);
    c.spec(p, t, v)
}

fn pendulum_moving_attachment(ctx: &Context) -> Spec {
    let c = Coords::new(ctx, &["x0", "theta"]);
    let p = params(ctx, &["m0", "m", "L", "g"]);
    let [m0, m, l, g] = [&p[0], &p[1], &p[2], &p[3]];
    let (x0, th) = (&c.q[0], &c.q[1]);
    let r = vec3(x0 - &(l * &th.sin()), ctx.int(0), -(l * &th.cos()));
    let t = &(&(&half(ctx) * m0) * &c.qd[0].powi(2)) + &(&(&half(ctx) * m) * &norm2(&c.dt3(&r)));
    let v = &(m * g) * &(l + &r[2]);
    c.spec(p, t, v)
}

fn pendulum_varying_rope(ctx: &Context) -> Spec {
    let c = Coords::new(ctx, &["x0", "L", "theta"]);
    let p = params(ctx, &["m0", "m", "g"]);
    let [m0, m, g] = [&p[0], &p[1], &p[2]];
    let (x0, l, th) = (&c.q[0], &c.q[1], &c.q[2]);
    let r = vec3(x0 - &(l * &th.sin()), ctx.int(0), -(l * &th.cos()));
    let t = &(&(&half(ctx) * m0) * &c.qd[0].powi(2)) + &(&(&half(ctx) * m) * &norm2(&c.dt3(&r)));
    let v = &(m * g) * &r[2];
    c.spec(p, t, v)
}

fn spherical_pendulum(ctx: &Context) -> Spec {
    let c = Coords::new(ctx, &["phi_x", "phi_y"]);
    let p = params(ctx, &["m", "L", "g"]);
    let [m, l, g] = [&p[0], &p[1], &p[2]];
    let r_nb = mat_mul(&rx(ctx, &c.q[0]), &ry(ctx, &c.q[1]));
    let r = scale(
        &-l,
        &mat_vec(&r_nb, &vec3(ctx.int(0), ctx.int(0), ctx.int(1))),
    );
    let t = &(&half(ctx) * m) * &norm2(&c.dt3(&r));
    let v = &(m * g) * &(l + &r[2]);
    c.spec(p, t, v)
}

fn spherical_pendulum_moving_attachment(ctx: &Context) -> Spec {
    let c = Coords::new(ctx, &["x0", "y0", "z0", "phi_x", "phi_y"]);
    let p = params(ctx, &["m0", "m", "L", "g"]);
    let [m0, m, l, g] = [&p[0], &p[1], &p[2], &p[3]];
    let o = vec3(c.q[0].clone(), c.q[1].clone(), c.q[2].clone());
    let r_nb = mat_mul(&rx(ctx, &c.q[3]), &ry(ctx, &c.q[4]));
    let r = add(
        &o,
        &scale(
            &-l,
            &mat_vec(&r_nb, &vec3(ctx.int(0), ctx.int(0), ctx.int(1))),
        ),
    );
    let t = &(&(&half(ctx) * m0) * &norm2(&c.dt3(&o))) + &(&(&half(ctx) * m) * &norm2(&c.dt3(&r)));
    let v = &(&(m0 * g) * &c.q[2]) + &(&(m * g) * &(l + &r[2]));
    c.spec(p, t, v)
}

fn overhead_crane_3d(ctx: &Context) -> Spec {
    let c = Coords::new(ctx, &["x", "y", "alpha", "beta"]);
    let p = params(ctx, &["R", "m_t", "m_b", "m_p", "I_p", "g"]);
    let [r, m_t, m_b, m_p, i_p, g] = [&p[0], &p[1], &p[2], &p[3], &p[4], &p[5]];
    let (x, y, al, be) = (&c.q[0], &c.q[1], &c.q[2], &c.q[3]);
    let pos = vec3(
        x + &(&(r * &be.cos()) * &al.sin()),
        y + &(r * &be.sin()),
        -(&(r * &al.cos()) * &be.cos()),
    );
    let h = half(ctx);
    let t = &(&(&(&(&h * m_b) * &c.qd[1].powi(2))
        + &(&(&h * m_t) * &(&c.qd[0].powi(2) + &c.qd[1].powi(2))))
        + &(&(&h * m_p) * &norm2(&c.dt3(&pos))))
        + &(&(&h * i_p) * &(&c.qd[2].powi(2) + &c.qd[3].powi(2)));
    let v = &(m_p * g) * &(r + &pos[2]);
    c.spec(p, t, v)
}

fn double_pendulum_crane(ctx: &Context) -> Spec {
    let c = Coords::new(ctx, &["z", "l1", "theta1", "theta2"]);
    let p = params(ctx, &["M", "m_h", "m_p", "I_h", "I_p", "l2", "g"]);
    let [mt, m_h, m_p, i_h, i_p, l2, g] = [&p[0], &p[1], &p[2], &p[3], &p[4], &p[5], &p[6]];
    let (z, l1, th1, th2) = (&c.q[0], &c.q[1], &c.q[2], &c.q[3]);
    let p_tr = vec3(z.clone(), ctx.int(0), ctx.int(0));
    let p_h = add(
        &p_tr,
        &vec3(l1 * &th1.sin(), -(l1 * &th1.cos()), ctx.int(0)),
    );
    let p_p = add(&p_h, &vec3(l2 * &th2.sin(), -(l2 * &th2.cos()), ctx.int(0)));
    let h = half(ctx);
    let t = &(&(&(&(&(&h * mt) * &norm2(&c.dt3(&p_tr))) + &(&(&h * m_h) * &norm2(&c.dt3(&p_h))))
        + &(&(&h * i_h) * &c.qd[2].powi(2)))
        + &(&(&h * m_p) * &norm2(&c.dt3(&p_p))))
        + &(&(&h * i_p) * &c.qd[3].powi(2));
    let v = &(&(&(g * mt) * &p_tr[1]) + &(&(g * m_h) * &p_h[1])) + &(&(g * m_p) * &p_p[1]);
    c.spec(p, t, v)
}

fn knuckle_boom_crane(ctx: &Context) -> Spec {
    let c = Coords::new(ctx, &["alpha", "beta", "gamma", "d", "theta1", "theta2"]);
    let p = params(
        ctx,
        &[
            "m_B", "m_J", "m", "l_B", "l_J", "I_tot", "I_B", "I_J", "I_Bz", "I_Jz", "m_T", "h_T",
            "g",
        ],
    );
    let [
        m_b,
        m_j,
        m,
        l_b,
        l_j,
        i_tot,
        i_b,
        i_j,
        i_bz,
        i_jz,
        m_t,
        h_t,
        g,
    ] = std::array::from_fn(|i| &p[i]);
    let (al, be, ga, d, th1, th2) = (&c.q[0], &c.q[1], &c.q[2], &c.q[3], &c.q[4], &c.q[5]);
    let (zero, one) = (ctx.int(0), ctx.int(1));
    let h = half(ctx);
    let ex = vec3(one.clone(), zero.clone(), zero.clone());

    let r_t = rz(ctx, al);
    let r_b = mat_mul(&r_t, &ry(ctx, &-be));
    let r_j = mat_mul(&r_t, &ry(ctx, &-ga));
    let e_b = mat_vec(&r_b, &ex);
    let e_j = mat_vec(&r_j, &ex);

    let p_t = vec3(zero.clone(), zero.clone(), -(&h * h_t));
    let p_b = scale(&(&h * l_b), &e_b);
    let knuckle = scale(l_b, &e_b);
    let p_j = add(&knuckle, &scale(&(&h * l_j), &e_j));
    let tip = add(&knuckle, &scale(l_j, &e_j));
    let rope = mat_vec(
        &mat_mul(&mat_mul(&r_t, &rx(ctx, th1)), &ry(ctx, &-th2)),
        &vec3(zero.clone(), zero.clone(), -&one),
    );
    let pos = add(&tip, &scale(d, &rope));

    let w_t = vec3(zero.clone(), zero.clone(), c.qd[0].clone());
    let w_b = add(
        &w_t,
        &mat_vec(&r_t, &vec3(zero.clone(), -&c.qd[1], zero.clone())),
    );
    let w_j = add(
        &w_t,
        &mat_vec(&r_t, &vec3(zero.clone(), -&c.qd[2], zero.clone())),
    );

    let diag = |a: &Ex, b: &Ex, cc: &Ex| -> M3 {
        [
            [a.clone(), zero.clone(), zero.clone()],
            [zero.clone(), b.clone(), zero.clone()],
            [zero.clone(), zero.clone(), cc.clone()],
        ]
    };
    let j_t = diag(&zero, &zero, i_tot);
    let j_b = diag(&zero, i_b, i_bz);
    let j_j = diag(&zero, i_j, i_jz);
    let rotational = |w: &V3, r: &M3, j: &M3| -> Ex {
        &h * &inner(w, &mat_vec(&mat_mul(&mat_mul(r, j), &transpose(r)), w))
    };

    let t_tower = rotational(&w_t, &r_t, &j_t);
    let t_boom = &(&(&h * m_b) * &norm2(&c.dt3(&p_b))) + &rotational(&w_b, &r_b, &j_b);
    let t_jib = &(&(&h * m_j) * &norm2(&c.dt3(&p_j))) + &rotational(&w_j, &r_j, &j_j);
    let t_payload = &(&h * m) * &norm2(&c.dt3(&pos));
    let t = &(&(&t_tower + &t_boom) + &t_jib) + &t_payload;
    let v = g * &(&(&(&(m_t * &p_t[2]) + &(m_b * &p_b[2])) + &(m_j * &p_j[2])) + &(m * &pos[2]));
    c.spec(p, t, v)
}

fn bifilar_crane_payload(ctx: &Context) -> Spec {
    let c = Coords::new(ctx, &["phi", "psi", "theta", "x", "y", "z", "alpha"]);
    let p = params(ctx, &["h0", "b", "c", "m1", "m2", "l_p", "l_c", "g"]);
    let [h0, b, cc, m1, m2, l_p, l_c, g] = std::array::from_fn(|i| &p[i]);
    let (phi, psi, th) = (&c.q[0], &c.q[1], &c.q[2]);
    let (zero, two) = (ctx.int(0), ctx.int(2));
    let h = half(ctx);
    let s = ctx.symbol("s");

    // eqs. (9)-(10): a, cos(beta), sin(beta)
    let a = (&h0.powi(2) + &b.powi(2)).sqrt();
    let cbeta = b / &a;
    let sbeta = h0 / &a;

    let r = vec3(c.q[3].clone(), c.q[4].clone(), c.q[5].clone());
    let r_r = rz(ctx, &c.q[6]);
    let r_21 = mat_mul(&ry(ctx, psi), &rx(ctx, phi));
    let r_th = mat_mul(&r_21, &rz(ctx, th));
    let pm_kin = mat_vec(&r_21, &vec3(zero.clone(), zero.clone(), -h0));

    // eqs. (11)-(15): the cable geometry
    let a2c2 = &a.powi(2) + &cc.powi(2);
    let two_ac = &(&two * &a) * cc;
    let l1_sq = &a2c2 - &(&two_ac * &(&(&cbeta * &psi.cos()) + &(&sbeta * &psi.sin())));
    let l2_sq = &a2c2 - &(&two_ac * &(&(&cbeta * &psi.cos()) - &(&sbeta * &psi.sin())));
    let c_p = &psi.cos() * cc;
    let d_sq = &(&b.powi(2) + &c_p.powi(2)) - &(&(&(&two * b) * &c_p) * &th.cos());
    let h1 = (&l1_sq - &d_sq).sqrt();
    let h2 = (&l2_sq - &d_sq).sqrt();
    let height = &h * &(&h1 + &h2);
    let pm = mat_vec(&r_21, &vec3(zero.clone(), zero.clone(), -&height));
    let p_e = add(&r, &mat_vec(&r_r, &pm));

    // eqs. (29)-(32): rho a / 2 times the integral of |p'|^2 along each rod
    let payload_point = add(
        &r,
        &mat_vec(
            &r_r,
            &add(
                &pm_kin,
                &mat_vec(&r_th, &vec3(s.clone(), zero.clone(), zero.clone())),
            ),
        ),
    );
    let cart_point = add(
        &r,
        &mat_vec(&r_r, &vec3(s.clone(), zero.clone(), zero.clone())),
    );
    let t1 = &(m1 / &(&two * l_p))
        * &norm2(&c.dt3(&payload_point))
            .expand()
            .integrate_definite(&s, &-(&h * l_p), &(&h * l_p));
    let t2 = &(m2 / &(&two * l_c))
        * &norm2(&c.dt3(&cart_point))
            .expand()
            .integrate_definite(&s, &-(&h * l_c), &(&h * l_c));
    let t = &t1 + &t2;
    let v = &(&(m1 * g) * &p_e[2]) + &(&(m2 * g) * &r[2]);
    c.spec(p, t, v)
}
