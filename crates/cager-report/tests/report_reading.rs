//! What a reader sees in a report: a colour scale that spreads the bulk of the error, shading
//! visible under dark colours, frames chosen with a reason, the page's order and names, and
//! what an edited file's page says. On the embedded MD2 character.

mod common;

use cager::cage::{generate_cage, CageOptions};
use cager::container::CagerFile;
use cager::io::FrameSource;
use cager::pipeline::{fit_to_file, FitRun, SequenceOptions};
use cager_report::colour::viridis;
use cager_report::render::{shade_vertices, Camera, View};
use cager_report::{percentile, vertex_errors, write_report, ReportOptions};
use common::pixels;
use std::path::{Path, PathBuf};

fn faerie() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../cager-cli/assets/faerie.md2"
    ))
}

/// The faerie fitted with a generated 80-vertex cage (max error about 40 %, RMS about 3 %:
/// a few vertices far worse than the rest), written to `dir/faerie.cager`.
fn fitted_faerie(dir: &Path) -> (CagerFile, FrameSource) {
    let source = FrameSource::open(&faerie()).expect("faerie opens");
    let rest = source.read_frame(0).expect("frame 0");
    let options = CageOptions {
        vertices: 80,
        offset: 0.04,
        ..CageOptions::default()
    };
    let (cage, _) = generate_cage(&rest, &options).expect("cage");
    let path = dir.join("faerie.cager");
    fit_to_file(
        &source,
        cage,
        "faerie_cage.obj",
        &SequenceOptions::default(),
        &path,
        &FitRun::default(),
    )
    .expect("fit");
    (CagerFile::read(&path).expect("reads back"), source)
}

fn small() -> ReportOptions {
    ReportOptions {
        panel_width: 200,
        panel_height: 220,
        supersample: 2,
        ..ReportOptions::default()
    }
}

#[test]
fn the_colour_scale_spreads_the_bulk_of_the_error_and_names_the_max() {
    let dir = tempfile::tempdir().unwrap();
    let (file, source) = fitted_faerie(dir.path());
    let out = dir.path().join("r");
    let summary = write_report(&file, Some(&source), &small(), &out).unwrap();
    // The top of the bar is the 99th percentile of the shown vertex errors, the max beyond it.
    let phi = file.header.rest_coordinates().unwrap();
    let diag = cager::mesh::bounding_box_diagonal(&file.header.rest_mesh.vertices);
    let mut errors: Vec<f64> = summary
        .shown_frames
        .iter()
        .flat_map(|&k| {
            let recon = cager::fit::apply_cage(phi.as_ref(), &file.cage_f64(k));
            vertex_errors(&source.read_frame(k).unwrap().vertices, &recon, diag)
        })
        .collect();
    errors.sort_by(f64::total_cmp);
    let p99 = percentile(&errors, 99.0);
    assert!(
        (summary.colour_bar_max - p99).abs() <= 1e-12 * p99,
        "{summary:?}"
    );
    assert_eq!(summary.shown_error_max, *errors.last().unwrap());
    assert!(
        summary.shown_error_max > 1.5 * summary.colour_bar_max,
        "{summary:?}"
    );
    let above = errors.iter().filter(|&&e| e > p99).count();
    assert!(above * 100 <= errors.len(), "at most 1 % above the top");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn on_a_tight_cage_the_error_colours_are_not_all_the_dark_end() {
    // The crane with its Nested Cages cage: a max error near 2 %, most vertices at 0.1-0.3 %.
    // With the bar up to the single worst vertex nearly every pixel would be viridis' dark
    // purple end (red above green); with the 99th percentile most of the mesh is past it.
    let d = PathBuf::from(env!("CAGER_SHARED_DATA_DIR"));
    if !d.exists() {
        return eprintln!("skipping: {} not found", d.display());
    }
    let frames: Vec<PathBuf> = (0..24)
        .map(|k| d.join(format!("sequences/crane/mesh_{k:04}.obj.gz")))
        .collect();
    let source = FrameSource::from_files(frames).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("crane.cager");
    let cage = cager::io::read_mesh(&d.join("cages/crane_f0_nestedcage_500.obj")).unwrap();
    let options = SequenceOptions::default();
    fit_to_file(&source, cage, "crane", &options, &path, &FitRun::default()).unwrap();
    let file = CagerFile::read(&path).unwrap();
    let out = dir.path().join("r");
    // The mesh's colours alone: no cage drawn over them, the camera these counts were made with.
    let options = ReportOptions {
        cage_overlay: false,
        azimuth_deg: Some(30.0),
        ..small()
    };
    let summary = write_report(&file, Some(&source), &options, &out).unwrap();
    assert!(
        summary.shown_error_max > 2.0 * summary.colour_bar_max,
        "{summary:?}"
    );
    // The worst frame's errors sit in the middle of the scale.
    let worst = file.summary["error"]["worst_frame"].as_u64().unwrap() as usize;
    assert!(summary.shown_frames.contains(&worst));
    let k = worst;
    let (px, width) = pixels(&out.join(format!("frame_{k:04}.png")));
    let pw = small().panel_width;
    let mesh: Vec<[u8; 3]> = px
        .iter()
        .enumerate()
        .filter(|(i, _)| (pw + 2..2 * pw - 2).contains(&(i % width)) && i / width > 70)
        .map(|(_, p)| *p)
        .filter(|p| p.iter().any(|&c| c < 235))
        .collect();
    assert!(mesh.len() > 1000, "{} mesh pixels", mesh.len());
    let past_dark_end = mesh.iter().filter(|p| p[1] > p[0]).count();
    assert!(
        2 * past_dark_end > mesh.len(),
        "frame {k}: {past_dark_end} of {} reconstruction pixels past viridis' dark end",
        mesh.len()
    );
}

#[test]
fn shading_stays_visible_under_the_darkest_error_colour() {
    // The faerie's rest mesh, all at the colour of error 0.
    let mesh = FrameSource::open(&faerie()).unwrap().read_frame(0).unwrap();
    let (v, f) = (&mesh.vertices, &mesh.faces);
    let camera = Camera::framing(v, &View::auto(v), 100, 100, 0.05).unwrap();
    let luma = |c: [f32; 3]| 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    let dark = shade_vertices(v, f, &vec![viridis(0.0); v.len()], &camera);
    let l: Vec<f32> = dark.iter().map(|&c| luma(c)).collect();
    let spread =
        l.iter().copied().fold(f32::MIN, f32::max) - l.iter().copied().fold(f32::MAX, f32::min);
    // viridis(0) has a luma of 0.09: a product shading alone spreads it by under 0.06.
    assert!(
        spread > 0.15,
        "luma spread {spread} under viridis(0): {l:?}"
    );
    // Light colours keep their look: a lit grey is not washed out to white.
    let grey = shade_vertices(v, f, &vec![[0.8, 0.81, 0.84]; v.len()], &camera);
    assert!(grey.iter().all(|c| c.iter().all(|&x| x < 0.99)), "{grey:?}");
}

#[test]
fn the_page_shows_images_first_names_its_inputs_and_says_why_each_frame() {
    let dir = tempfile::tempdir().unwrap();
    let (file, source) = fitted_faerie(dir.path());
    let out = dir.path().join("r");
    let summary = write_report(&file, Some(&source), &small(), &out).unwrap();
    assert_eq!(summary.shown_frames.len(), 3);
    assert!(
        !summary.shown_frames.contains(&0),
        "the rest frame's error is 0"
    );
    let worst = file.summary["error"]["worst_frame"].as_u64().unwrap() as usize;
    let reasons: Vec<(usize, &str)> = summary
        .shown_frames
        .iter()
        .copied()
        .zip(summary.shown_because.iter().map(String::as_str))
        .collect();
    assert!(
        reasons
            .iter()
            .any(|(k, w)| *k == worst && w.starts_with("largest RMS error")),
        "{reasons:?}"
    );
    assert!(
        reasons.iter().any(|(_, w)| w.starts_with("median RMS")),
        "{reasons:?}"
    );
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let at = |needle: &str| {
        html.find(needle)
            .unwrap_or_else(|| panic!("{needle}: {html}"))
    };
    assert!(at("<img") < at("<h2>Summary"), "images before the tables");
    assert!(at("<h2>Summary") < at("<h2>Parameters"));
    // The input, the cage and the solver are named at the top.
    assert!(at("<th>input</th>") < at("<img"));
    assert!(html.contains("faerie_cage.obj; 80 vertices") || html.contains("faerie_cage.obj;"));
    assert!(
        html.contains("τ 0.1") && html.contains("prior weight 0.5"),
        "{html}"
    );
    for (k, why) in &reasons {
        assert!(
            html.contains(&format!("frame {k} ("))
                && html.contains(&format!("shown for its {why}")),
            "{k}: {why}"
        );
    }
    assert!(html.contains("99th percentile"));
}

#[test]
fn an_edited_file_says_what_changed_and_the_error_before_and_after() {
    let dir = tempfile::tempdir().unwrap();
    let (file, source) = fitted_faerie(dir.path());
    let mut cages = file.cages.clone();
    for k in [5, 6, 7] {
        cages[k][10][0] += 2.0;
    }
    let input = dir.path().join("faerie.cager");
    let (edited, _) = cager::edit::edited_file(&file, cages, &input);
    let out = dir.path().join("r");
    let summary = write_report(&edited, Some(&source), &small(), &out).unwrap();
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let before = file.summary["error"]["rms"].as_f64().unwrap();
    assert!(
        html.contains("Edited file, from")
            && html.contains("3 of 198 frames changed (5-7), 1 of 80 cage vertices moved"),
        "{html}"
    );
    assert!(
        html.contains(&format!(
            "Error before the edit (the fit&#39;s): RMS {before:.4} %"
        )) || html.contains(&format!(
            "Error before the edit (the fit's): RMS {before:.4} %"
        )),
        "{html}"
    );
    let after = summary.rms.unwrap();
    assert!(
        after > before,
        "moving a vertex makes the fit worse: {after} vs {before}"
    );
    assert!(html.contains(&format!("RMS {after:.4} %")), "{html}");
    // The summary table shows the original fit's figures, not dashes.
    assert!(html.contains("Summary of the fit, before the edit"));
    assert!(
        html.contains(&format!("<td class=\"n\">{before:.4}</td>")),
        "{html}"
    );
}

/// The value of attribute `name` in the SVG element `line`.
fn attr(line: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let start = line.find(&key)? + key.len();
    Some(line[start..].split('"').next()?.to_string())
}

#[test]
fn plots_keep_legends_off_the_data_and_rms_on_its_own_axis() {
    use cager::metrics::FrameError;
    use cager_report::plots::{error_plot, plot_svg, spectrum_plot};
    // Max errors ten times the RMS, as in real fits.
    let errors: Vec<FrameError> = (0..50)
        .map(|k| FrameError {
            rms: 0.1 + 0.002 * k as f64,
            max: 1.0 + 0.05 * (k % 7) as f64,
            kg: 1.0,
        })
        .collect();
    let svg = plot_svg(&error_plot(&errors));
    let frame = svg.lines().find(|l| l.contains("stroke=\"#333\"")).unwrap();
    let top: f64 = attr(frame, "y").unwrap().parse().unwrap();
    let height: f64 = attr(frame, "height").unwrap().parse().unwrap();
    // Every legend entry is above the data rectangle.
    let legends: Vec<&str> = svg
        .lines()
        .filter(|l| l.contains("class=\"legend\""))
        .collect();
    assert_eq!(legends.len(), 2);
    for l in &legends {
        let y: f64 = attr(l, "y1").unwrap().parse().unwrap();
        assert!(y < top, "legend at {y}, data from {top}");
    }
    // RMS on the left axis, max on the right: the RMS curve spans most of the height.
    let span = |name: &str| {
        let l = svg
            .lines()
            .find(|l| l.contains(&format!("data-name=\"{name}")))
            .unwrap();
        let ys: Vec<f64> = attr(l, "points")
            .unwrap()
            .split_whitespace()
            .map(|p| p.split(',').nth(1).unwrap().parse().unwrap())
            .collect();
        let axis = attr(l, "data-axis").unwrap();
        let hi = ys.iter().copied().fold(f64::MIN, f64::max);
        let lo = ys.iter().copied().fold(f64::MAX, f64::min);
        ((hi - lo) / height, axis)
    };
    let (rms_span, rms_axis) = span("RMS");
    let (_, max_axis) = span("max");
    assert_eq!((rms_axis.as_str(), max_axis.as_str()), ("left", "right"));
    assert!(
        rms_span > 0.3,
        "the RMS curve spans {rms_span} of the height"
    );
    assert!(svg.contains("class=\"y2\""), "right axis ticks");

    // Cut-off labels: on a white halo, at opposite ends when there are two.
    let phi = [8.0, 4.0, 2.0, 0.5, 0.01];
    let handles = [7.0, 1.0, 0.2, 0.05, 0.001];
    let svg = plot_svg(&spectrum_plot(&phi, &handles, Some(0.1)));
    let labels: Vec<&str> = svg.lines().filter(|l| l.contains("marker-label")).collect();
    assert_eq!(labels.len(), 2);
    assert!(labels.iter().all(|l| l.contains("paint-order=\"stroke\"")));
    let anchors: Vec<String> = labels
        .iter()
        .map(|l| attr(l, "text-anchor").unwrap())
        .collect();
    assert_ne!(anchors[0], anchors[1]);
}
