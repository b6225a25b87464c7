//! Internal (ring) tooth compliance, MODEL.md A17: a rack-like straight-flank beam clamped at the ring root
//! circle, half thickness h(y) = π m/4 + (y_p − y) tan α₀ with y measured from the root towards the tip,
//! generic Timoshenko-beam integrals (bending, shear, axial) and no ring foundation compliance.

use super::Elastic;
use super::quadrature::Quadrature;
use super::tooth::ToothCompliance;
use crate::geometry::GearGeometry;
use crate::math;

/// Compliances of the ring tooth loaded at contact radius `contact_radius` [m] with the load inclined at
/// `load_angle` [rad] to the normal of the tooth centre line (the local pressure angle of the ring).
pub fn ring_tooth_compliance(
    ring: &GearGeometry,
    contact_radius: f64,
    load_angle: f64,
    elastic: &Elastic,
    quadrature: &Quadrature,
) -> ToothCompliance {
    let m = ring.module;
    let tan0 = math::tan(ring.pressure_angle);
    let y_p = ring.root_radius - ring.pitch_radius;
    let half = |y: f64| 0.25 * std::f64::consts::PI * m + (y_p - y) * tan0;
    let y_k = ring.root_radius - contact_radius;
    let h_k = half(y_k);
    let (sb, cb) = math::sin_cos(load_angle);
    let eb = elastic.modulus * ring.face_width;
    let [bending, shear, axial] = quadrature.integrate(0.0, y_k, |y| {
        let h = half(y);
        let moment_arm = (y_k - y) * cb - h_k * sb;
        [
            1.5 * moment_arm * moment_arm / (eb * h * h * h),
            1.2 * (1.0 + elastic.poisson) * cb * cb / (eb * h),
            sb * sb / (2.0 * eb * h),
        ]
    });
    ToothCompliance {
        bending,
        shear,
        axial,
    }
}
