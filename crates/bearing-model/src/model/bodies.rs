//! The bodies' part of the right-hand side with a moving housing: the housing's and the
//! resonances' velocities and accelerations, and the forces and stretches of the chain's
//! links (the bodies, their coordinates and the sensor: [`crate::housing`]).
//!
//! From the top of the chain down, body `k` (mass `m_k`, kg, at `p_k`, m) feels its own
//! link to the body below, `−K_k (p_k − p_{k−1}) − C_k (ṗ_k − ṗ_{k−1})` (N; `p_{−1}` = the
//! ground, 0; `K_k = k_k I`, `C_k = c_k I` for an isotropic link, 2×2 matrices with
//! principal axes otherwise, `crate::housing`), and the reaction of the link above it;
//! the housing also feels the balls' force `g` (N) and its acceleration solves
//! `(m_h I + m_b Σ n nᵀ) r̈_h = g + (links)`
//! (`crate::housing::HousingModel::housing_acceleration`; `docs/model.md` §14).

use super::BearingModel;
use crate::housing::HousingModel;

impl BearingModel {
    /// The bodies' part of the right-hand side (housing and resonances, `crate::housing`):
    /// their velocities and accelerations into `dydt`, given the balls' force `g` (N) on
    /// the housing and the cage angle's `(cos, sin)`; returns the housing's acceleration
    /// `r̈_h` (m/s²).
    pub(super) fn bodies_rhs(
        &self,
        h: &HousingModel,
        g: [f64; 2],
        cage: [f64; 2],
        y: &[f64],
        dydt: &mut [f64],
    ) -> [f64; 2] {
        let l = &self.layout;
        let (bp, n) = (l.body_positions(), l.n_dof());
        let (p, v) = (&y[bp.clone()], &y[n + bp.start..n + bp.end]);
        dydt[bp.clone()].copy_from_slice(v);
        // the bodies' (x, y) pairs, cut to one length (no bounds checks below)
        let (p, _) = p.as_chunks::<2>();
        let nb = p.len();
        let (v, _) = v[..2 * nb].as_chunks::<2>();
        let (acc, _) = dydt[n + bp.start..n + bp.start + 2 * nb].as_chunks_mut::<2>();
        let bodies = &h.bodies[..nb];
        // from the top of the chain down: body k feels its own link (to the body below)
        // and the reaction of the link above it
        let mut above = [0.0; 2];
        for k in (1..nb).rev() {
            let b = &bodies[k];
            let (dp, dv) = (
                [0, 1].map(|a| p[k][a] - p[k - 1][a]),
                [0, 1].map(|a| v[k][a] - v[k - 1][a]),
            );
            let f = b.link_force(dp, dv);
            for axis in 0..2 {
                acc[k][axis] = (f[axis] - above[axis]) * b.inv_mass;
            }
            above = f;
        }
        let f = bodies[0].link_force(p[0], v[0]);
        let a_h = [0, 1].map(|axis| g[axis] + (f[axis] - above[axis]));
        let a_h = h.housing_acceleration(a_h, cage);
        acc[0] = a_h;
        a_h
    }

    /// Force (N) of link `k` (the spring and damper between body `k` and the body below
    /// it, the ground for the housing) on body `k`:
    /// `−K_k (p_k − p_{k−1}) − C_k (ṗ_k − ṗ_{k−1})`.
    #[inline]
    pub(super) fn link_force(&self, h: &HousingModel, k: usize, y: &[f64]) -> [f64; 2] {
        let (dp, dv) = self.link_stretch(k, y);
        h.bodies[k].link_force(dp, dv)
    }

    /// Stretch (m) and stretch rate (m/s) of link `k` in `(x, y)`: `p_k − p_{k−1}` and
    /// `ṗ_k − ṗ_{k−1}` (`p_{−1}` = the ground, 0).
    #[inline]
    pub(super) fn link_stretch(&self, k: usize, y: &[f64]) -> ([f64; 2], [f64; 2]) {
        let l = &self.layout;
        let (mut dp, mut dv) = ([0.0; 2], [0.0; 2]);
        for axis in 0..2 {
            let j = l.body_index(k) + axis;
            (dp[axis], dv[axis]) = (y[j], y[l.velocity_index(j)]);
            if k > 0 {
                let jb = l.body_index(k - 1) + axis;
                dp[axis] -= y[jb];
                dv[axis] -= y[l.velocity_index(jb)];
            }
        }
        (dp, dv)
    }
}
