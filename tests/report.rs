//! The design report as a reviewer opens it: `hardpoint report` writes one HTML file that an
//! HTML5 parser (html5ever) reads without an error, with every section, its images decoding as
//! PNG and its plots as SVG with axes; the baseline beside the design when given.

use std::process::Command;

use base64::Engine as _;
use html5ever::parse_document;
use html5ever::tendril::TendrilSink;
use markup5ever_rcdom::{Handle, NodeData, RcDom};

fn report(args: &[&str]) -> String {
    let dir = std::env::temp_dir().join(format!(
        "hardpoint-report-{}-{}",
        std::process::id(),
        args.len()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("report.html");
    let mut all = vec!["report"];
    all.extend_from_slice(args);
    let out_arg = out.display().to_string();
    all.extend_from_slice(&["--out", &out_arg]);
    let run = Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(&all)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let html = std::fs::read_to_string(&out).expect("written");
    let _ = std::fs::remove_dir_all(&dir);
    html
}

/// An element: its tag, attributes and the text of its direct text children.
type Element = (String, Vec<(String, String)>, String);

/// Every element under `node`.
fn elements(node: &Handle, out: &mut Vec<Element>) {
    if let NodeData::Element { name, attrs, .. } = &node.data {
        let text: String = node
            .children
            .borrow()
            .iter()
            .filter_map(|c| match &c.data {
                NodeData::Text { contents } => Some(contents.borrow().to_string()),
                _ => None,
            })
            .collect();
        let attrs = attrs
            .borrow()
            .iter()
            .map(|a| (a.name.local.to_string(), a.value.to_string()))
            .collect();
        out.push((name.local.to_string(), attrs, text));
    }
    for child in node.children.borrow().iter() {
        elements(child, out);
    }
}

fn parse(html: &str) -> (RcDom, Vec<Element>) {
    let dom = parse_document(RcDom::default(), Default::default())
        .from_utf8()
        .read_from(&mut html.as_bytes())
        .expect("parses");
    let mut all = Vec::new();
    elements(&dom.document, &mut all);
    (dom, all)
}

fn attr<'a>(attrs: &'a [(String, String)], key: &str) -> Option<&'a str> {
    attrs
        .iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
}

#[test]
fn the_report_parses_and_has_every_section_its_images_and_its_plots() {
    let html = report(&[
        "presets/saloon.toml",
        "--baseline",
        "presets/saloon_subframe.toml",
    ]);
    let (dom, all) = parse(&html);
    assert!(
        dom.errors.borrow().is_empty(),
        "HTML5 parse errors: {:?}",
        dom.errors.borrow()
    );
    let ids: Vec<&str> = all
        .iter()
        .filter(|(tag, _, _)| tag == "section")
        .filter_map(|(_, a, _)| attr(a, "id"))
        .collect();
    assert_eq!(
        ids,
        [
            "design",
            "views",
            "hardpoints",
            "curves",
            "metrics",
            "ride",
            "handling",
            "kc"
        ]
    );
    // The views: four PNGs that decode, 960 × 600.
    let images: Vec<&str> = all
        .iter()
        .filter(|(tag, _, _)| tag == "img")
        .filter_map(|(_, a, _)| attr(a, "src"))
        .collect();
    assert_eq!(images.len(), 4);
    for src in images {
        let data = src
            .strip_prefix("data:image/png;base64,")
            .expect("an embedded PNG");
        let png = base64::engine::general_purpose::STANDARD
            .decode(data)
            .expect("base64");
        let (w, h, _) = hardpoint::io::png_image::decode_png(&png).expect("decodes");
        assert_eq!((w, h), (960, 600));
    }
    // Plots: each an SVG with a title, named axes and the baseline's curve.
    let svgs = all.iter().filter(|(tag, _, _)| tag == "svg").count();
    assert!(svgs >= 20, "{svgs} plots");
    assert!(html.contains("Camber to body (deg)") && html.contains("Wheel travel (mm)"));
    assert!(html.contains("Body roll (deg)") && html.contains("Rack travel (mm)"));
    // In roll, camber against the road, plotted and in the metrics table.
    assert!(html.contains("Camber to road (deg)") && html.contains("<td>roll camber to road</td>"));
    assert!(html.contains("Frequency (Hz)"), "the Bode plots");
    // The baseline: its colour (dashes are short segments in plotters' SVG) and its legend.
    assert!(
        html.contains("#3C6EC8") && html.contains("baseline"),
        "the baseline drawn"
    );
    // Tables: the hardpoints with the baseline's Δ, the Olley checks, the K&C gradients.
    assert!(html.contains("<th>Δx</th>"));
    assert!(html.contains("Checks against"));
    assert!(html.contains("compliance_steer_deg_per_kn"));
    let texts: Vec<&str> = all.iter().map(|(_, _, t)| t.as_str()).collect();
    assert!(texts.iter().any(|t| t.contains("lca_front")));
    // The hash of the design's text, as the report says.
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/presets/saloon.toml"))
        .unwrap();
    let hash = format!("{:016x}", hardpoint::io::report::fnv1a64(&text));
    assert!(html.contains(&hash));
}

#[test]
fn a_design_without_ride_or_bushings_says_why_not() {
    // The Formula Student car has ride data but ideal joints: no K&C gradients.
    let html = report(&["presets/formula_student.toml"]);
    let (dom, _) = parse(&html);
    assert!(dom.errors.borrow().is_empty());
    assert!(html.contains("Every joint is ideal"));
    assert!(
        html.contains("Rocker angle (deg)"),
        "actuation plots where the design has a rocker"
    );
    assert!(!html.contains("Δx"), "no baseline, no deltas");
}
