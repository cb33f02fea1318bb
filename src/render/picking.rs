//! CPU-side picking and the ray maths of dragging a point: nearest hardpoint under the cursor,
//! a drag in the view plane, a drag along one axis.

use glam::{Vec2, Vec3};

use super::camera::{Camera, Ray};

/// The index of the point nearest the cursor on screen within `radius_px`, preferring the one
/// nearer the eye when two are equally near on screen (within a pixel).
pub(crate) fn pick_nearest(
    camera: &Camera,
    size: Vec2,
    cursor: Vec2,
    points: &[Vec3],
    radius_px: f32,
) -> Option<usize> {
    let mut best: Option<(usize, f32, f32)> = None;
    for (i, point) in points.iter().enumerate() {
        let Some((pixel, depth)) = camera.project(*point, size) else {
            continue;
        };
        let distance = (pixel - cursor).length();
        if distance > radius_px {
            continue;
        }
        let better = match best {
            None => true,
            Some((_, d, z)) => distance < d - 1.0 || (distance < d + 1.0 && depth < z),
        };
        if better {
            best = Some((i, distance, depth));
        }
    }
    best.map(|(i, _, _)| i)
}

/// Where a ray meets the plane through `point` with normal `normal`; `None` when parallel.
pub(crate) fn ray_plane(ray: &Ray, point: Vec3, normal: Vec3) -> Option<Vec3> {
    let denominator = ray.direction.dot(normal);
    if denominator.abs() < 1e-6 {
        return None;
    }
    let t = (point - ray.origin).dot(normal) / denominator;
    Some(ray.origin + ray.direction * t)
}

/// Dragging in the view plane: the point under the cursor on the plane through `start` facing
/// the eye.
pub(crate) fn drag_in_view_plane(
    camera: &Camera,
    size: Vec2,
    cursor: Vec2,
    start: Vec3,
) -> Option<Vec3> {
    ray_plane(&camera.ray(cursor, size), start, camera.backward())
}

/// Dragging along an axis: the point of the line `start + t·axis` nearest the cursor's ray.
/// `None` when the axis points along the ray (no unique answer).
pub(crate) fn drag_along_axis(
    camera: &Camera,
    size: Vec2,
    cursor: Vec2,
    start: Vec3,
    axis: Vec3,
) -> Option<Vec3> {
    let ray = camera.ray(cursor, size);
    let axis = axis.normalize();
    // Closest points of two lines: solve for t on the axis (Ericson, "Real-Time Collision
    // Detection", 5.1.8).
    let r = start - ray.origin;
    let b = axis.dot(ray.direction);
    let denominator = 1.0 - b * b;
    if denominator < 1e-6 {
        return None;
    }
    let t = (b * r.dot(ray.direction) - r.dot(axis)) / denominator;
    Some(start + axis * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::camera::{Projection, StandardView};

    fn front_camera() -> Camera {
        Camera {
            target: Vec3::ZERO,
            distance: 5.0,
            yaw: 0.0,
            pitch: 0.0,
            projection: Projection::Orthographic { height: 2.0 },
            road_roll: 0.0,
        }
    }

    #[test]
    fn picks_the_point_under_the_cursor_and_nothing_far_from_any() {
        let camera = front_camera();
        let size = Vec2::new(800.0, 400.0);
        let points = [Vec3::new(0.0, 0.5, 0.25), Vec3::new(0.0, -0.5, 0.25)];
        assert_eq!(
            pick_nearest(&camera, size, Vec2::new(503.0, 152.0), &points, 8.0),
            Some(0)
        );
        assert_eq!(
            pick_nearest(&camera, size, Vec2::new(300.0, 150.0), &points, 8.0),
            Some(1)
        );
        assert_eq!(
            pick_nearest(&camera, size, Vec2::new(400.0, 150.0), &points, 8.0),
            None
        );
    }

    #[test]
    fn of_two_points_on_one_pixel_the_nearer_is_picked() {
        let camera = front_camera();
        let size = Vec2::new(800.0, 400.0);
        // Same Y and Z: one behind the other along the view direction (−X).
        let points = [Vec3::new(-0.3, 0.5, 0.25), Vec3::new(0.3, 0.5, 0.25)];
        assert_eq!(
            pick_nearest(&camera, size, Vec2::new(500.0, 150.0), &points, 8.0),
            Some(1)
        );
    }

    #[test]
    fn dragging_in_the_view_plane_follows_the_cursor_at_the_point_depth() {
        let camera = Camera::standard(StandardView::Iso, Vec3::splat(-1.0), Vec3::splat(1.0), 2.0);
        let size = Vec2::new(800.0, 400.0);
        let start = Vec3::new(0.2, 0.1, 0.3);
        let (pixel, _) = camera.project(start, size).expect("visible");
        let moved =
            drag_in_view_plane(&camera, size, pixel + Vec2::new(40.0, 0.0), start).expect("hit");
        // In the plane through the start, facing the eye, and under the new cursor position.
        assert!((moved - start).dot(camera.backward()).abs() < 1e-4);
        let (back, _) = camera.project(moved, size).expect("visible");
        assert!(
            (back - (pixel + Vec2::new(40.0, 0.0))).length() < 0.05,
            "{back}"
        );
    }

    #[test]
    fn dragging_along_an_axis_moves_only_along_it() {
        let camera = Camera::standard(StandardView::Iso, Vec3::splat(-1.0), Vec3::splat(1.0), 2.0);
        let size = Vec2::new(800.0, 400.0);
        let start = Vec3::new(0.2, 0.1, 0.3);
        let (pixel, _) = camera.project(start, size).expect("visible");
        let moved = drag_along_axis(&camera, size, pixel + Vec2::new(0.0, -30.0), start, Vec3::Z)
            .expect("hit");
        assert!((moved.x - start.x).abs() < 1e-6 && (moved.y - start.y).abs() < 1e-6);
        assert!(
            moved.z > start.z + 0.01,
            "dragging up raises the point: {moved}"
        );
    }

    #[test]
    fn a_ray_parallel_to_the_plane_misses() {
        let ray = Ray {
            origin: Vec3::ZERO,
            direction: Vec3::X,
        };
        assert!(ray_plane(&ray, Vec3::Z, Vec3::Z).is_none());
        assert_eq!(
            ray_plane(
                &Ray {
                    origin: Vec3::ZERO,
                    direction: Vec3::Z
                },
                Vec3::Z * 2.0,
                Vec3::Z
            ),
            Some(Vec3::Z * 2.0)
        );
    }
}
