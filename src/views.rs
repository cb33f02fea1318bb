//! The design's standard views rendered offscreen as PNG, for the design report: what the
//! `report` command and the app's File ▸ Export report both embed (so the app needs nothing of
//! the command line).

use crate::io::report::ReportView;
use crate::kinematics::{AxlePosition, Design, Motion};
use crate::render::{
    Camera, Construction, Offscreen, PosedAxle, Scene, SceneOptions, StandardView,
};

/// The parts of `design`'s axles at `positions` that a drawing adds to the linkage at the
/// design position: the subframes as tubes and the bushings as sleeves (what `render` and the
/// report's views draw).
pub(crate) fn drawn_parts(
    design: &Design,
    positions: &[AxlePosition],
) -> (Vec<crate::render::Tube>, Vec<crate::render::BushingMark>) {
    let tubes = crate::analysis::subframe_tubes(design, positions)
        .into_iter()
        .map(|(a, b, diameter)| crate::render::Tube { a, b, diameter })
        .collect();
    let bushings = crate::analysis::bushing_marks(design, positions)
        .into_iter()
        .map(|(at, axis)| crate::render::BushingMark { at, axis })
        .collect();
    (tubes, bushings)
}

/// The report's four views at the design position: iso; front with the roll-centre
/// construction; side with the anti lines; top. A view that cannot be drawn (no GPU adapter, a
/// geometry that does not pose) says why instead.
pub fn report_views(design: &Design) -> Vec<ReportView> {
    let views = [
        ("Iso", StandardView::Iso, Construction::default()),
        (
            "Front, with the roll-centre construction",
            StandardView::Front,
            Construction {
                front_view: true,
                roll_axis: true,
                ..Construction::default()
            },
        ),
        (
            "Side, with the anti-geometry lines",
            StandardView::Side,
            Construction {
                side_view: true,
                ..Construction::default()
            },
        ),
        ("Top", StandardView::Top, Construction::default()),
    ];
    let (width, height) = (960, 600);
    let axles: Vec<AxlePosition> = [AxlePosition::Front, AxlePosition::Rear]
        .into_iter()
        .filter(|p| design.axle(*p).is_some())
        .collect();
    let solved = crate::analysis::pose_axles(design, &axles, Motion::Bump, 0.0);
    let (tubes, bushings) = drawn_parts(design, &axles);
    let mut target = Offscreen::with_samples(width, height, 4).map_err(|e| e.to_string());
    views
        .into_iter()
        .map(|(title, view, construction)| {
            let png = (|| -> Result<Vec<u8>, String> {
                let solved = solved.as_ref().map_err(|e| e.to_string())?;
                let target = target.as_mut().map_err(|e| e.clone())?;
                let posed = PosedAxle::kinematic(solved);
                let scene = Scene::build(
                    &posed,
                    &SceneOptions {
                        construction,
                        outline_wheels: view != StandardView::Iso,
                        cg: design.vehicle.cg(),
                        tubes: tubes.clone(),
                        bushings: bushings.clone(),
                        ..SceneOptions::default()
                    },
                );
                let camera =
                    Camera::standard(view, scene.min, scene.max, width as f32 / height as f32);
                let mut image = target.render(&scene, &camera).map_err(|e| e.to_string())?;
                crate::render::labels::stamp_labels(
                    &mut image,
                    &scene.labels,
                    &scene.wheels,
                    &camera,
                );
                crate::render::labels::stamp_annotations(&mut image, &scene.patches, &camera);
                crate::io::png_image::encode_png(image.width, image.height, &image.pixels)
                    .map_err(|e| e.to_string())
            })();
            ReportView {
                title: title.to_owned(),
                png,
            }
        })
        .collect()
}
