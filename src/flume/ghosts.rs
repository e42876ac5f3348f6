//! The ghost nodes of the mirrored wall pressure (`wall_pressure =
//! "mirrored"`, the modified dynamic boundary of English et al. 2022): for
//! each fixed boundary particle, its mirror image across the flume's wall
//! face, which the builder writes into the case's `GHOSTS`.
//!
//! The faces are the fixed boundary chain's pieces
//! ([`FlumeGeometry::pieces`]), with the water on each piece's left. The
//! first row of boundary particles stands on a piece and the water's
//! first row a spacing in front of it, so the face between wall and water
//! is half a spacing in front of the piece. A particle at distance d
//! behind its nearest piece is mirrored across that face: its ghost is
//! (2 d + dx) along the piece's normal into the water. Where the nearest
//! point is a corner of the chain, the normal is the direction from the
//! particle to the corner, or, for the corner's own particle, the mean of
//! the two pieces' normals.

use crate::gen::waveflume_aau::FlumeGeometry;
use crate::solver::numerics::Ghosts;

/// The ghost vectors of particles 1..=nbf at (xp[k], zp[k]) (1-based).
pub(super) fn ghosts(geo: &FlumeGeometry, xp: &[f64], zp: &[f64], nbf: usize) -> Ghosts {
    let pieces: Vec<((f64, f64), (f64, f64))> = geo
        .pieces()
        .into_iter()
        .map(|(_, a, b)| (a, b))
        .filter(|(a, b)| (b.0 - a.0).hypot(b.1 - a.1) > 1e-9)
        .collect();
    let tol = 1e-6 * geo.dx;
    let to = (1..=nbf)
        .map(|k| {
            let (n, d) = nearest(&pieces, (xp[k], zp[k]), tol);
            let s = 2.0 * d + geo.dx;
            [s * n.0, s * n.1]
        })
        .collect();
    Ghosts { to }
}

/// The unit normal into the water at the nearest point of the chain to
/// `p`, and the distance from `p` behind the face along it.
fn nearest(pieces: &[((f64, f64), (f64, f64))], p: (f64, f64), tol: f64) -> ((f64, f64), f64) {
    // (distance, closest point, normal of the piece, whether at an end)
    let mut best: Option<(f64, (f64, f64), (f64, f64), bool)> = None;
    let mut at_corner = (0.0, 0.0);
    for &(a, b) in pieces {
        let (lx, lz) = (b.0 - a.0, b.1 - a.1);
        let len = lx.hypot(lz);
        let n = (-lz / len, lx / len);
        let t = (((p.0 - a.0) * lx + (p.1 - a.1) * lz) / (len * len)).clamp(0.0, 1.0);
        let q = (a.0 + t * lx, a.1 + t * lz);
        let d = (q.0 - p.0).hypot(q.1 - p.1);
        let end = t <= 0.0 || t >= 1.0;
        if d <= tol {
            // a particle on the chain: every piece through it counts
            at_corner = (at_corner.0 + n.0, at_corner.1 + n.1);
        }
        if best.is_none_or(|(bd, ..)| d < bd - tol) {
            best = Some((d, q, n, end));
        }
    }
    let Some((d, q, n, end)) = best else {
        return ((0.0, 1.0), 0.0);
    };
    if d <= tol {
        let l = at_corner.0.hypot(at_corner.1);
        return if l > 0.0 {
            ((at_corner.0 / l, at_corner.1 / l), 0.0)
        } else {
            (n, 0.0)
        };
    }
    if end {
        ((( q.0 - p.0) / d, (q.1 - p.1) / d), d)
    } else {
        // behind the piece (in front of it the distance is negative)
        (n, (q.0 - p.0) * n.0 + (q.1 - p.1) * n.1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn geo() -> FlumeGeometry {
        FlumeGeometry {
            dx: 0.02,
            dz: 0.02,
            x_paddle: 0.5,
            x_wall: 5.0,
            depth: 0.4,
            toe_length: 0.0,
            toe_height: 0.0,
            toe_crest: 0.0,
            platform_z: 0.6,
            platform_length: 0.0,
            thickness: 0.1,
            paddle_top: 0.8,
            rows_behind: 6,
        }
    }

    /// Mirror images across the face half a spacing in front of the bed
    /// and of the wall, and along the diagonal under the corner.
    #[test]
    fn ghosts_mirror_across_the_face() {
        let g = geo();
        let pts = [
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, -0.03),
            (5.01, 0.2),
            (5.0, 0.0),
            (5.03, -0.04),
        ];
        let xp: Vec<f64> = std::iter::once(0.0).chain(pts.iter().map(|p| p.0)).collect();
        let zp: Vec<f64> = std::iter::once(0.0).chain(pts.iter().map(|p| p.1)).collect();
        let gh = ghosts(&g, &xp, &zp, pts.len());
        let want = [
            // the left end: on the bed only (nothing left of it)
            [0.0, 0.02],
            [0.0, 0.02],
            [0.0, 0.08],
            [-0.04, 0.0],
            // the corner of bed and wall: the mean of up and left
            [-0.02 / 2f64.sqrt(), 0.02 / 2f64.sqrt()],
            // under and behind the corner: toward it, 2 * 0.05 + dx
            [-0.12 * 0.6, 0.12 * 0.8],
        ];
        for (k, (got, w)) in gh.to.iter().zip(want).enumerate() {
            assert!(
                (got[0] - w[0]).abs() < 1e-12 && (got[1] - w[1]).abs() < 1e-12,
                "particle {}: {:?}, want {:?}",
                k + 1,
                got,
                w
            );
        }
    }
}
