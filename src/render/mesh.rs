//! The unit meshes every object is an instance of: a sphere of radius 1 at the origin and a
//! closed cylinder of radius 1 from z = 0 to z = 1.

use std::f32::consts::TAU;

/// A vertex: position and unit normal, in the mesh's own frame.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
}

/// Triangles (counter-clockwise seen from outside).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
}

/// A UV sphere of radius 1: `rings` latitude bands, `segments` around.
pub(crate) fn unit_sphere(rings: u32, segments: u32) -> Mesh {
    let mut mesh = Mesh::default();
    for ring in 0..=rings {
        let polar = std::f32::consts::PI * ring as f32 / rings as f32;
        for segment in 0..=segments {
            let azimuth = TAU * segment as f32 / segments as f32;
            let n = [
                polar.sin() * azimuth.cos(),
                polar.sin() * azimuth.sin(),
                polar.cos(),
            ];
            mesh.vertices.push(Vertex {
                position: n,
                normal: n,
            });
        }
    }
    let row = segments + 1;
    for ring in 0..rings {
        for segment in 0..segments {
            let a = ring * row + segment;
            let b = a + row;
            mesh.indices
                .extend_from_slice(&[a, b, a + 1, a + 1, b, b + 1]);
        }
    }
    mesh
}

/// A closed cylinder of radius 1 along +Z from 0 to 1: smooth sides, flat caps.
pub(crate) fn unit_cylinder(segments: u32) -> Mesh {
    let mut mesh = Mesh::default();
    for segment in 0..=segments {
        let angle = TAU * segment as f32 / segments as f32;
        let (x, y) = (angle.cos(), angle.sin());
        for z in [0.0, 1.0] {
            mesh.vertices.push(Vertex {
                position: [x, y, z],
                normal: [x, y, 0.0],
            });
        }
    }
    for segment in 0..segments {
        let a = segment * 2;
        mesh.indices
            .extend_from_slice(&[a, a + 2, a + 1, a + 1, a + 2, a + 3]);
    }
    for (z, normal_z) in [(0.0f32, -1.0f32), (1.0, 1.0)] {
        let centre = mesh.vertices.len() as u32;
        mesh.vertices.push(Vertex {
            position: [0.0, 0.0, z],
            normal: [0.0, 0.0, normal_z],
        });
        for segment in 0..=segments {
            let angle = TAU * segment as f32 / segments as f32;
            mesh.vertices.push(Vertex {
                position: [angle.cos(), angle.sin(), z],
                normal: [0.0, 0.0, normal_z],
            });
        }
        for segment in 0..segments {
            let (a, b) = (centre + 1 + segment, centre + 2 + segment);
            if normal_z > 0.0 {
                mesh.indices.extend_from_slice(&[centre, a, b]);
            } else {
                mesh.indices.extend_from_slice(&[centre, b, a]);
            }
        }
    }
    mesh
}

/// A triangular plate of unit thickness: the triangle (0, 0), (1, 0), (0, 1) from z = −½ to ½,
/// its faces and its three sides flat-shaded. An instance's transform maps the triangle's two
/// edges and the thickness onto any plate (a rocker drawn at its real size).
pub(crate) fn unit_prism() -> Mesh {
    let mut mesh = Mesh::default();
    let corners = [[0.0f32, 0.0], [1.0, 0.0], [0.0, 1.0]];
    let quad = |mesh: &mut Mesh, points: [[f32; 3]; 4], normal: [f32; 3]| {
        let start = mesh.vertices.len() as u32;
        for position in points {
            mesh.vertices.push(Vertex { position, normal });
        }
        mesh.indices
            .extend_from_slice(&[start, start + 1, start + 2, start, start + 2, start + 3]);
    };
    // The two faces (the top counter-clockwise from +z, the bottom from −z).
    for (z, order) in [(0.5f32, [0usize, 1, 2]), (-0.5, [0, 2, 1])] {
        let start = mesh.vertices.len() as u32;
        for k in order {
            mesh.vertices.push(Vertex {
                position: [corners[k][0], corners[k][1], z],
                normal: [0.0, 0.0, z.signum()],
            });
        }
        mesh.indices
            .extend_from_slice(&[start, start + 1, start + 2]);
    }
    // The sides: edge P → Q (counter-clockwise), its outward normal (dy, −dx).
    for k in 0..3 {
        let (p, q) = (corners[k], corners[(k + 1) % 3]);
        let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
        let length = (dx * dx + dy * dy).sqrt();
        quad(
            &mut mesh,
            [
                [p[0], p[1], -0.5],
                [q[0], q[1], -0.5],
                [q[0], q[1], 0.5],
                [p[0], p[1], 0.5],
            ],
            [dy / length, -dx / length, 0.0],
        );
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Twice the signed volume by the divergence theorem: positive when every triangle winds
    /// counter-clockwise seen from outside.
    fn volume(mesh: &Mesh) -> f32 {
        mesh.indices
            .chunks(3)
            .map(|t| {
                let p = |i: u32| glam::Vec3::from_array(mesh.vertices[i as usize].position);
                p(t[0]).dot(p(t[1]).cross(p(t[2]))) / 6.0
            })
            .sum()
    }

    #[test]
    fn meshes_are_closed_outward_and_of_the_right_size() {
        let sphere = unit_sphere(24, 32);
        let v = volume(&sphere);
        assert!(
            (v - 4.0 / 3.0 * std::f32::consts::PI).abs() < 0.05,
            "sphere volume {v}"
        );
        let cylinder = unit_cylinder(64);
        let v = volume(&cylinder);
        assert!(
            (v - std::f32::consts::PI).abs() < 0.01,
            "cylinder volume {v}"
        );
        // The plate: half a unit square's area, unit thick; every face's normal points away
        // from its centre (1/3, 1/3, 0).
        let prism = unit_prism();
        let v = volume(&prism);
        assert!((v - 0.5).abs() < 1e-6, "prism volume {v}");
        let centre = glam::Vec3::new(1.0 / 3.0, 1.0 / 3.0, 0.0);
        for t in prism.indices.chunks(3) {
            let vertex = |i: u32| prism.vertices[i as usize];
            let mid = t
                .iter()
                .map(|i| glam::Vec3::from_array(vertex(*i).position))
                .sum::<glam::Vec3>()
                / 3.0;
            let normal = glam::Vec3::from_array(vertex(t[0]).normal);
            assert!(normal.dot(mid - centre) > 0.0, "an inward normal at {mid}");
        }
        for m in [&sphere, &cylinder, &prism] {
            assert!(m.indices.iter().all(|i| (*i as usize) < m.vertices.len()));
        }
    }
}
