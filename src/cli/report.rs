//! `report DESIGN --out report.html [--baseline OTHER.toml]`: the design report
//! (`crate::io::report`) with the four views rendered offscreen.

use std::path::Path;

use super::{CliError, Outcome, emit, load_with_text};
use crate::analysis::{Analysis, AnalysisSettings};
use crate::io::report::{Baseline, ReportInput, ReportView, write_report};
use crate::kinematics::{AxlePosition, Design, Motion};
use crate::render::{
    Camera, Construction, Offscreen, PosedAxle, Scene, SceneOptions, StandardView,
};

/// The report's four views at the design position: iso; front with the roll-centre
/// construction; side with the anti lines; top. A view that cannot be drawn (no GPU adapter, a
/// geometry that does not pose) says why instead.
pub(crate) fn report_views(design: &Design) -> Vec<ReportView> {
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

pub(super) fn report(
    design_arg: &Path,
    baseline: Option<&Path>,
    out: &Path,
) -> Result<Outcome, CliError> {
    let (text, design, path) = load_with_text(design_arg)?;
    let analysis = Analysis::compute(&design, &AnalysisSettings::default());
    let base = match baseline {
        Some(b) => {
            let (_, design, path) = load_with_text(b)?;
            let analysis = Analysis::compute(&design, &AnalysisSettings::default());
            Some((path, design, analysis))
        }
        None => None,
    };
    let name = base
        .as_ref()
        .map(|(p, _, _)| p.display().to_string())
        .unwrap_or_default();
    let html = write_report(&ReportInput {
        design: &design,
        file: Some(path.display().to_string()),
        text: &text,
        analysis: &analysis,
        baseline: base.as_ref().map(|(_, design, analysis)| Baseline {
            name: &name,
            design,
            analysis,
        }),
        views: report_views(&design),
    });
    let mut inputs = vec![path.as_path()];
    if let Some((p, _, _)) = &base {
        inputs.push(p.as_path());
    }
    emit(Some(out), &inputs, html.as_bytes())?;
    Ok(Outcome::Done)
}
