//! The visual report: rasteriser properties, colour map and bar, SVG plots, and whole reports of
//! the embedded MD2 character (with and without its frames, and with frames that do not match).

mod common;

use cager::cage::{generate_cage, CageOptions};
use cager::codec::ErrorKind;
use cager::container::CagerFile;
use cager::io::FrameSource;
use cager::metrics::FrameError;
use cager::pipeline::{fit_to_file, FitReport, FitRun, SequenceOptions};
use cager_report::colour::{draw_colour_bar, nice_ticks, to_rgb8, viridis, BarRect};
use cager_report::plots::{error_plot, mark_bound, plot_svg, spectrum_plot};
use cager_report::render::{Camera, Canvas, FrontRule, Image, View};
use cager_report::{write_fit_report, write_report, ErrorBound, ReportOptions};
use common::pixels;
use std::path::{Path, PathBuf};

const RED: [f32; 3] = [1.0, 0.0, 0.0];
const BLUE: [f32; 3] = [0.0, 0.0, 1.0];

fn faerie() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../cager-cli/assets/faerie.md2"
    ))
}

/// `source` fitted with a cage generated around its frame 0, written to `path`.
fn fit_generated(source: &FrameSource, vertices: usize, offset: f64, path: &Path) -> FitReport {
    let rest = source.read_frame(0).expect("frame 0");
    let options = CageOptions {
        vertices,
        offset,
        ..CageOptions::default()
    };
    let (cage, _) = generate_cage(&rest, &options).expect("cage");
    fit_to_file(
        source,
        cage,
        "generated",
        &SequenceOptions::default(),
        path,
        &FitRun::default(),
    )
    .expect("fit")
    .report
}

/// The faerie fitted with a generated 80-vertex cage, written to `dir/faerie.cager`.
fn fitted_faerie(dir: &Path) -> (CagerFile, FrameSource) {
    let source = FrameSource::open(&faerie()).expect("faerie opens");
    let path = dir.join("faerie.cager");
    fit_generated(&source, 80, 0.04, &path);
    (CagerFile::read(&path).expect("reads back"), source)
}

fn small() -> ReportOptions {
    ReportOptions {
        panel_width: 160,
        panel_height: 180,
        supersample: 2,
        ..ReportOptions::default()
    }
}

#[test]
fn a_triangle_covers_the_pixels_whose_centres_it_contains() {
    let mut c = Canvas::new(20, 20, [1.0; 3]);
    // Legs of 10 pixels: centres (x + ½, y + ½) with x + y <= 9 are inside: 10·11/2 = 55.
    c.fill_triangle(
        [[0.0, 0.0, 1.0], [10.0, 0.0, 1.0], [0.0, 10.0, 1.0]],
        [RED; 3],
    );
    let covered = c.depth.iter().filter(|d| d.is_finite()).count();
    assert_eq!(covered, 55);
    assert_eq!(c.colour[2 * 20 + 2], RED);
    assert_eq!(c.colour[8 * 20 + 8], [1.0; 3]);
    // The other winding covers the same pixels.
    let mut d = Canvas::new(20, 20, [1.0; 3]);
    d.fill_triangle(
        [[0.0, 0.0, 1.0], [0.0, 10.0, 1.0], [10.0, 0.0, 1.0]],
        [RED; 3],
    );
    assert_eq!(c.depth, d.depth);
}

#[test]
fn a_nearer_triangle_hides_a_farther_one_in_either_order() {
    let far = [[0.0, 0.0, 5.0], [20.0, 0.0, 5.0], [0.0, 20.0, 5.0]];
    let near = [[0.0, 0.0, 1.0], [20.0, 0.0, 1.0], [0.0, 20.0, 1.0]];
    for near_first in [true, false] {
        let mut c = Canvas::new(20, 20, [1.0; 3]);
        if near_first {
            c.fill_triangle(near, [BLUE; 3]);
            c.fill_triangle(far, [RED; 3]);
        } else {
            c.fill_triangle(far, [RED; 3]);
            c.fill_triangle(near, [BLUE; 3]);
        }
        assert_eq!(c.colour[3 * 20 + 3], BLUE, "near first: {near_first}");
        assert_eq!(c.depth[3 * 20 + 3], 1.0);
    }
}

#[test]
fn gouraud_colours_interpolate_between_the_corners() {
    let mut c = Canvas::new(40, 40, [1.0; 3]);
    c.fill_triangle(
        [[0.0, 0.0, 1.0], [40.0, 0.0, 1.0], [0.0, 40.0, 1.0]],
        [RED, BLUE, [0.0, 1.0, 0.0]],
    );
    let corner = c.colour[0];
    assert!(corner[0] > 0.95 && corner[1] < 0.05 && corner[2] < 0.05);
    // Halfway along the first edge: half red, half blue.
    let mid = c.colour[20];
    assert!((mid[0] - 0.5).abs() < 0.05 && (mid[2] - 0.5).abs() < 0.05);
}

#[test]
fn a_line_is_hidden_behind_a_surface_only_when_depth_tested() {
    let mut c = Canvas::new(20, 20, [1.0; 3]);
    c.fill_triangle(
        [[-5.0, -5.0, 1.0], [40.0, -5.0, 1.0], [-5.0, 40.0, 1.0]],
        [[1.0; 3]; 3],
    );
    c.draw_line([0.0, 5.5, 3.0], [20.0, 5.5, 3.0], 2.0, RED, 1.0, Some(0.1));
    assert_eq!(c.colour[5 * 20 + 3], [1.0; 3], "behind the surface: hidden");
    c.draw_line([0.0, 5.5, 0.5], [20.0, 5.5, 0.5], 2.0, RED, 1.0, Some(0.1));
    assert_eq!(c.colour[5 * 20 + 3], RED, "in front: drawn");
    c.draw_line([0.0, 12.5, 3.0], [20.0, 12.5, 3.0], 2.0, BLUE, 0.5, None);
    assert_eq!(c.colour[12 * 20 + 3], [0.5, 0.5, 1.0], "x-ray: blended");
}

#[test]
fn supersampling_averages_the_samples() {
    let mut c = Canvas::new(4, 2, [1.0; 3]);
    c.colour[0] = [0.0; 3];
    let img = c.downsample(2);
    assert_eq!((img.width, img.height), (2, 1));
    // Three white samples and one black: 3/4 of 255.
    assert_eq!(img.pixel(0, 0), [191, 191, 191]);
    assert_eq!(img.pixel(1, 0), [255, 255, 255]);
}

#[test]
fn the_camera_frames_every_point_inside_the_margin() {
    let pts = vec![
        [0.0, 0.0, 0.0],
        [1.0, 2.0, 0.5],
        [-1.0, 3.0, 2.0],
        [0.3, -1.0, 1.0],
    ];
    for view in [
        View::auto(&pts),
        View {
            up_axis: 2,
            azimuth_deg: -70.0,
            elevation_deg: 40.0,
        },
    ] {
        let cam = Camera::framing(&pts, &view, 200, 100, 0.1).expect("frames");
        let proj: Vec<[f64; 3]> = pts.iter().map(|&p| cam.project(p)).collect();
        for p in &proj {
            assert!(p[0] >= 20.0 - 1e-9 && p[0] <= 180.0 + 1e-9, "{p:?}");
            assert!(p[1] >= 10.0 - 1e-9 && p[1] <= 90.0 + 1e-9, "{p:?}");
        }
        // The tighter direction touches its margins.
        let xs = proj.iter().map(|p| p[0]);
        let ys = proj.iter().map(|p| p[1]);
        let span_x = xs.clone().fold(f64::MIN, f64::max) - xs.fold(f64::MAX, f64::min);
        let span_y = ys.clone().fold(f64::MIN, f64::max) - ys.fold(f64::MAX, f64::min);
        assert!((span_x - 160.0).abs() < 1e-6 || (span_y - 80.0).abs() < 1e-6);
    }
    // Up is up: a higher point is drawn higher (smaller row).
    let view = View {
        up_axis: 1,
        azimuth_deg: 30.0,
        elevation_deg: 15.0,
    };
    let cam = Camera::framing(&pts, &view, 100, 100, 0.1).unwrap();
    assert!(cam.project([0.0, 2.0, 0.0])[1] < cam.project([0.0, 0.0, 0.0])[1]);
    assert!(Camera::framing(&[], &view, 10, 10, 0.1).is_err());
}

#[test]
fn viridis_runs_from_dark_purple_to_yellow_with_rising_lightness() {
    assert_eq!(to_rgb8(viridis(0.0)), [68, 1, 84]);
    assert_eq!(to_rgb8(viridis(1.0)), [253, 231, 37]);
    assert_eq!(viridis(-3.0), viridis(0.0));
    assert_eq!(viridis(7.0), viridis(1.0));
    let luma = |c: [f32; 3]| 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    let mut prev = -1.0;
    for i in 0..=100 {
        let l = luma(viridis(i as f64 / 100.0));
        assert!(l > prev, "lightness falls at {i}");
        prev = l;
    }
}

#[test]
fn the_colour_bar_ends_are_the_maps_ends_and_it_is_labelled() {
    let mut img = Image::new(200, 300, [255; 3]);
    let rect = BarRect {
        x: 20,
        y: 40,
        width: 20,
        height: 200,
    };
    draw_colour_bar(&mut img, rect, 0.8, "%", "error");
    assert_eq!(img.pixel(30, 40), to_rgb8(viridis(1.0)));
    assert_eq!(img.pixel(30, 239), to_rgb8(viridis(0.0)));
    assert_eq!(img.pixel(30, 140), to_rgb8(viridis(1.0 - 100.0 / 199.0)));
    // Tick labels are drawn to the right of the bar.
    let ink = (0..300)
        .flat_map(|y| (50..200).map(move |x| (x, y)))
        .filter(|&(x, y)| img.pixel(x, y) == [40, 40, 40])
        .count();
    assert!(ink > 200, "labels: {ink} dark pixels");
    assert_eq!(nice_ticks(0.0, 0.8, 6), vec![0.0, 0.2, 0.4, 0.6, 0.8]);
    assert_eq!(nice_ticks(0.0, 43.0, 6), vec![0.0, 10.0, 20.0, 30.0, 40.0]);
}

/// The `data-count` of every series and the `data-value` of every marker of an SVG plot.
fn read_plot(svg: &str) -> (Vec<(String, usize, usize)>, Vec<f64>) {
    let attr = |s: &str, name: &str| -> String {
        let key = format!("{name}=\"");
        let start = s.find(&key).expect(name) + key.len();
        s[start..].split('"').next().unwrap().to_string()
    };
    let series = svg
        .lines()
        .filter(|l| l.contains("class=\"series\""))
        .map(|l| {
            let points = attr(l, "points").split_whitespace().count();
            (
                attr(l, "data-name"),
                attr(l, "data-count").parse().unwrap(),
                points,
            )
        })
        .collect();
    let markers = svg
        .lines()
        .filter(|l| l.contains("class=\"marker\""))
        .map(|l| attr(l, "data-value").parse().unwrap())
        .collect();
    (series, markers)
}

#[test]
fn plots_hold_every_point_and_the_cut_off_at_tau_sigma_max() {
    let errors: Vec<FrameError> = (0..7)
        .map(|k| FrameError {
            rms: 0.1 * k as f64,
            max: 0.3 * k as f64,
            kg: 1.0,
        })
        .collect();
    let (series, markers) = read_plot(&plot_svg(&error_plot(&errors)));
    assert_eq!(series.len(), 2);
    for (name, count, points) in &series {
        assert_eq!((*count, *points), (7, 7), "{name}");
    }
    assert!(markers.is_empty());

    let phi = [8.0, 4.0, 2.0, 0.5, 0.01];
    let handles = [3.0, 1.0, 0.2, 0.05, 0.001];
    let (series, markers) = read_plot(&plot_svg(&spectrum_plot(&phi, &handles, Some(0.1))));
    assert_eq!(series.iter().map(|s| s.1).collect::<Vec<_>>(), vec![5, 5]);
    assert_eq!(markers.len(), 2);
    assert!((markers[0] - 0.8).abs() < 1e-12, "{markers:?}");
    assert!((markers[1] - 0.3).abs() < 1e-12, "{markers:?}");
    // The marker is drawn where the axis puts 0.8: between the rows of 1 and 0.5.
    let svg = plot_svg(&spectrum_plot(&phi, &handles, Some(0.1)));
    assert!(!svg.contains("NaN"));
    let (_, none) = read_plot(&plot_svg(&spectrum_plot(&phi, &handles, None)));
    assert!(none.is_empty());
}

/// Every `src="..."` of the page.
fn sources(html: &str) -> Vec<String> {
    html.split("src=\"")
        .skip(1)
        .map(|s| s.split('"').next().unwrap().to_string())
        .collect()
}

fn png_size(path: &Path) -> (u32, u32) {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(path).expect("png exists"),
    ));
    let reader = decoder.read_info().expect("valid png");
    let info = reader.info();
    (info.width, info.height)
}

#[test]
fn a_report_of_the_faerie_writes_every_file_and_a_self_contained_page() {
    let dir = tempfile::tempdir().unwrap();
    let (file, source) = fitted_faerie(dir.path());
    // The fit stored where its frames came from.
    let stored = file.header.source.clone().expect("source stored");
    assert!(Path::new(&stored).is_absolute() && stored.ends_with("faerie.md2"));

    let out = dir.path().join("report");
    let summary = write_report(&file, Some(&source), &small(), &out).expect("report");
    assert!(summary.with_input);
    // The worst frame and two others, never the rest frame (whose error is 0).
    let worst = file.summary["error"]["worst_frame"].as_u64().unwrap() as usize;
    let expected = summary.shown_frames.clone();
    assert_eq!(expected.len(), 3, "{expected:?}");
    assert!(
        expected.contains(&worst) && !expected.contains(&0),
        "{expected:?}"
    );
    // The re-measured error is the fit's own (same frames, same cages up to f32 storage).
    let rms = file.summary["error"]["rms"].as_f64().unwrap();
    assert!((summary.rms.unwrap() - rms).abs() < 1e-3 * rms.max(1.0));
    assert!(summary.colour_bar_max > 0.0);

    for name in [
        "rest.png",
        "error.svg",
        "jitter.svg",
        "spectrum.svg",
        "index.html",
    ] {
        assert!(summary.files.iter().any(|f| f == name), "{name} listed");
    }
    for f in &summary.files {
        assert!(out.join(f).is_file(), "{f} written");
    }
    assert_eq!(summary.files.last().map(String::as_str), Some("index.html"));
    for &k in &expected {
        let (w, h) = png_size(&out.join(format!("frame_{k:04}.png")));
        assert_eq!(w as usize, 2 * 160 + 150, "two panels and the colour bar");
        assert!(h as usize > 180);
    }
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let srcs = sources(&html);
    assert_eq!(srcs.len(), 1 + expected.len() + 3, "{srcs:?}");
    for s in &srcs {
        assert!(out.join(s).is_file(), "the page links {s}, which exists");
    }
    assert!(!html.contains("http:") && !html.contains("https:") && !html.contains("//"));
    assert!(html.contains("cond(Φ)") && html.contains("jitter ratio"));
    // No temporary files are left behind.
    let names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), summary.files.len(), "{names:?}");

    // The rest image shows red handle dots and orange cage lines.
    let rest = std::fs::read(out.join("rest.png")).unwrap();
    let mut reader = png::Decoder::new(std::io::Cursor::new(rest))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    reader.next_frame(&mut buf).unwrap();
    let reddish = buf
        .chunks_exact(3)
        .filter(|p| p[0] > 180 && p[1] < 60 && p[2] > 30 && p[2] < 110)
        .count();
    assert!(reddish > 50, "handle dots: {reddish} pixels");

    // Rendering is deterministic.
    let again = dir.path().join("again");
    write_report(&file, Some(&source), &small(), &again).unwrap();
    for f in &summary.files {
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            std::fs::read(again.join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn without_frames_the_report_says_so_and_renders_the_reconstruction() {
    let dir = tempfile::tempdir().unwrap();
    let (file, _) = fitted_faerie(dir.path());
    let out = dir.path().join("r");
    let options = ReportOptions {
        show_frames: Some(vec![5, 1, 5]),
        ..small()
    };
    let summary = write_report(&file, None, &options, &out).expect("report");
    assert!(!summary.with_input);
    assert_eq!(summary.shown_frames, vec![5, 1]);
    assert!(summary.notes.iter().any(|n| n.contains("not available")));
    assert!(out.join("frame_0005.png").is_file() && out.join("frame_0001.png").is_file());
    // The stored per-frame errors still give the error plot.
    assert!(out.join("error.svg").is_file());
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(html.contains("not available"));
    assert!(html.contains("reconstruction only"));

    let bad = ReportOptions {
        show_frames: Some(vec![100_000]),
        ..small()
    };
    let err = write_report(&file, None, &bad, &dir.path().join("bad")).unwrap_err();
    assert!(err.to_string().contains("frame 100000"), "{err}");
    let huge = ReportOptions {
        supersample: 1000,
        ..small()
    };
    let err = write_report(&file, None, &huge, &dir.path().join("bad")).unwrap_err();
    assert!(err.to_string().contains("at most 4096 samples"), "{err}");
}

#[test]
fn frames_that_do_not_match_the_file_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (file, _) = fitted_faerie(dir.path());
    let mut md2 = cager::io::read_md2(&faerie()).unwrap();
    for f in &mut md2.frames {
        f.pop();
    }
    md2.faces
        .retain(|t| t.iter().all(|&i| i < md2.frames[0].len()));
    let fewer = FrameSource::from_md2(md2, "fewer");
    let out = dir.path().join("r");
    let err = write_report(&file, Some(&fewer), &small(), &out).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("frame 0") && msg.contains("365 vertices") && msg.contains("366"),
        "{msg}"
    );
    assert!(!out.join("index.html").exists());

    let mut short = cager::io::read_md2(&faerie()).unwrap();
    short.frames.truncate(3);
    short.frame_names.truncate(3);
    let err = write_report(
        &file,
        Some(&FrameSource::from_md2(short, "s")),
        &small(),
        &out,
    )
    .unwrap_err();
    assert!(err.to_string().contains("3 frames"), "{err}");
}

#[test]
fn a_fresh_fit_is_reported_from_memory_like_its_file_reading_only_the_shown_frames() {
    // Twenty faerie frames as OBJ files, fitted; then a frame that is not shown is broken.
    let dir = tempfile::tempdir().unwrap();
    let frames_dir = dir.path().join("frames");
    std::fs::create_dir(&frames_dir).unwrap();
    let md2 = FrameSource::open(&faerie()).unwrap();
    for k in 0..20 {
        let mesh = md2.read_frame(k).unwrap();
        cager::io::write_mesh(&frames_dir.join(format!("f_{k:03}.obj")), &mesh).unwrap();
    }
    let source = FrameSource::open(&frames_dir).unwrap();
    let path = dir.path().join("f.cager");
    let rest = source.read_frame(0).unwrap();
    let cage_options = CageOptions {
        vertices: 60,
        offset: 0.05,
        ..CageOptions::default()
    };
    let (cage, _) = generate_cage(&rest, &cage_options).unwrap();
    let options = SequenceOptions::default();
    let run = FitRun {
        keep: true,
        ..FitRun::default()
    };
    let out = fit_to_file(&source, cage, "generated", &options, &path, &run).unwrap();
    let (fit, kept) = (out.report, out.file.expect("kept"));
    // The content kept in memory is the file's.
    let file = CagerFile::read(&path).unwrap();
    assert_eq!(kept.cages, file.cages);
    assert_eq!(kept.summary, file.summary);
    assert_eq!(
        kept.header.rest_mesh.vertices,
        file.header.rest_mesh.vertices
    );

    // Same frames, same pictures and page: the report from memory and `cager report FILE`.
    let a = dir.path().join("a");
    let b = dir.path().join("b");
    let from_memory = write_fit_report(&kept, &fit, &source, &small(), &a, &|_, _, _| {}).unwrap();
    let from_file = write_report(&file, Some(&source), &small(), &b).unwrap();
    assert_eq!(from_memory.shown_frames, from_file.shown_frames);
    assert_eq!(from_memory.files, from_file.files);
    for f in from_memory
        .files
        .iter()
        .filter(|f| f.ends_with(".png") || f.as_str() == "index.html")
    {
        assert!(
            std::fs::read(a.join(f)).unwrap() == std::fs::read(b.join(f)).unwrap(),
            "{f} differs"
        );
    }
    assert_eq!(from_memory.rms, Some(fit.error.rms));
    assert_eq!(from_memory.max, Some(fit.error.max));
    // The mesh's jitter comes from the fit too: the jitter plot has both series.
    let jitter = std::fs::read_to_string(a.join("jitter.svg")).unwrap();
    assert!(jitter.contains("input mesh"), "{jitter}");

    std::fs::write(frames_dir.join("f_007.obj"), "v 1 2\n").unwrap();
    let shown = ReportOptions {
        show_frames: Some(vec![0, 3]),
        ..small()
    };
    let c = dir.path().join("c");
    write_fit_report(&kept, &fit, &source, &shown, &c, &|_, _, _| {}).unwrap();
    // Measuring every frame reads the broken one.
    let err = write_report(&file, Some(&source), &shown, &dir.path().join("d")).unwrap_err();
    assert!(err.to_string().contains("f_007.obj"), "{err}");
    // A fit of other frames is refused.
    let mut short = fit.clone();
    short.per_frame.pop();
    let err = write_fit_report(&kept, &short, &source, &shown, &c, &|_, _, _| {}).unwrap_err();
    assert!(err.to_string().contains("19 frames"), "{err}");
}

/// The cage's orange (also blended over viridis and grey): red high, green and blue well below.
fn is_cage_colour(p: [u8; 3]) -> bool {
    let [r, g, b] = p.map(i32::from);
    r > 140 && r - g > 70 && b < 90
}

/// Distance in pixels from `p` to the segment a-b.
fn segment_distance(p: [f64; 2], a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let s = [p[0] - a[0], p[1] - a[1]];
    let t = if len2 > 0.0 {
        ((s[0] * d[0] + s[1] * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((s[0] - t * d[0]).powi(2) + (s[1] - t * d[1]).powi(2)).sqrt()
}

#[test]
fn the_cage_overlay_draws_cage_coloured_pixels_along_the_projected_cage_edges_only_when_on() {
    let dir = tempfile::tempdir().unwrap();
    let (file, source) = fitted_faerie(dir.path());
    let k = 40;
    let options = |overlay: bool| ReportOptions {
        show_frames: Some(vec![k]),
        cage_overlay: overlay,
        ..small()
    };
    let on = write_report(&file, Some(&source), &options(true), &dir.path().join("on")).unwrap();
    write_report(
        &file,
        Some(&source),
        &options(false),
        &dir.path().join("off"),
    )
    .unwrap();
    let name = format!("frame_{k:04}.png");
    let (on_px, w) = pixels(&dir.path().join("on").join(&name));
    let (off_px, _) = pixels(&dir.path().join("off").join(&name));
    let (pw, ph) = (160, 180);
    let top = cager_report::FRAME_PANEL_TOP;
    // The reconstruction panel: the right one of the two.
    let in_panel = |i: usize| {
        let (x, y) = (i % w, i / w);
        (pw..2 * pw).contains(&x) && (top..top + ph).contains(&y)
    };
    let cage_pixels = |px: &[[u8; 3]]| -> Vec<[f64; 2]> {
        (0..px.len())
            .filter(|&i| in_panel(i) && is_cage_colour(px[i]))
            .map(|i| [(i % w - pw) as f64 + 0.5, (i / w - top) as f64 + 0.5])
            .collect()
    };
    assert!(
        cage_pixels(&off_px).is_empty(),
        "no cage colour without the overlay"
    );
    let seen = cage_pixels(&on_px);
    assert!(seen.len() > 200, "{} cage-coloured pixels", seen.len());

    // Project the cage with the report's camera: the coloured pixels lie on its edges.
    let v = &on.view;
    let view = View {
        up_axis: v.up_axis,
        azimuth_deg: v.azimuth_deg,
        elevation_deg: v.elevation_deg,
    };
    let phi = file.header.rest_coordinates().unwrap();
    let cage = file.cage_f64(k);
    let recon = cager::fit::apply_cage(phi.as_ref(), &cage);
    let input = source.read_frame(k).unwrap().vertices;
    let cam = cager_report::frame_camera(Some(&input), &recon, Some(&cage), &view, &options(true))
        .unwrap();
    let proj: Vec<[f64; 3]> = cage.iter().map(|&p| cam.project(p)).collect();
    let edges = cager_report::render::unique_edges(&file.header.rest_cage.faces);
    let near = seen
        .iter()
        .filter(|&&p| {
            edges
                .iter()
                .any(|e| segment_distance(p, proj[e[0]], proj[e[1]]) < 3.5)
        })
        .count();
    assert!(
        near as f64 >= 0.97 * seen.len() as f64,
        "{near} of {} cage-coloured pixels lie on projected cage edges",
        seen.len()
    );
    // And the edges are covered: most projected edge midpoints inside the panel have a cage
    // pixel within 2 pixels.
    let mids: Vec<[f64; 2]> = edges
        .iter()
        .map(|e| {
            let (a, b) = (proj[e[0]], proj[e[1]]);
            [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
        })
        .collect();
    let covered = mids
        .iter()
        .filter(|m| seen.iter().any(|p| (p[0] - m[0]).hypot(p[1] - m[1]) < 2.0))
        .count();
    assert!(
        covered as f64 > 0.6 * mids.len() as f64,
        "{covered} of {} edge midpoints drawn",
        mids.len()
    );
}

/// A closed axis-aligned box from `lo` to `hi` appended to `v` and `f`: per face 4 vertices
/// of their own and 2 triangles wound outward.
fn push_box(v: &mut Vec<[f64; 3]>, f: &mut Vec<[usize; 3]>, lo: [f64; 3], hi: [f64; 3]) {
    for a in 0..3 {
        // The face at lo[a] or hi[a], spanned by the two other axes in cyclic order, so that
        // (b, c) turns counter-clockwise seen from +a.
        let (b, c) = ((a + 1) % 3, (a + 2) % 3);
        for high in [false, true] {
            let o = v.len();
            for (s, t) in [(false, false), (true, false), (true, true), (false, true)] {
                let mut p = lo;
                if high {
                    p[a] = hi[a];
                }
                if s {
                    p[b] = hi[b];
                }
                if t {
                    p[c] = hi[c];
                }
                v.push(p);
            }
            if high {
                f.extend([[o, o + 1, o + 2], [o, o + 2, o + 3]]);
            } else {
                f.extend([[o, o + 2, o + 1], [o, o + 3, o + 2]]);
            }
        }
    }
}

#[test]
fn the_front_view_faces_the_side_the_moving_leg_reaches_or_the_open_side() {
    // A body (closed box, y up) and a leg box below it that swings forward along `dir`.
    let (mut v, mut f) = (Vec::new(), Vec::new());
    push_box(&mut v, &mut f, [-0.3, 0.8, -0.2], [0.3, 2.0, 0.2]);
    push_box(&mut v, &mut f, [-0.1, 0.0, -0.1], [0.1, 0.8, 0.1]);
    // The closed surface's normals sum to zero: no open side.
    let total = f.iter().fold([0.0; 3], |acc, t| {
        let (a, b, c) = (v[t[0]], v[t[1]], v[t[2]]);
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [
            u[1] * w[2] - u[2] * w[1],
            u[2] * w[0] - u[0] * w[2],
            u[0] * w[1] - u[1] * w[0],
        ];
        [acc[0] + n[0], acc[1] + n[1], acc[2] + n[2]]
    });
    assert!(total.iter().all(|c| c.abs() < 1e-12), "{total:?}");
    for dir in [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [-0.6, 0.0, 0.8]] {
        let poses: Vec<Vec<[f64; 3]>> = (1..6)
            .map(|t| {
                let s = 0.08 * t as f64;
                v.iter()
                    .enumerate()
                    .map(|(i, p)| {
                        // The leg's lower end moves most: a kick.
                        let lift = if i >= 24 { s * (0.8 - p[1]) } else { 0.0 };
                        [p[0] + lift * dir[0], p[1], p[2] + lift * dir[2]]
                    })
                    .collect()
            })
            .collect();
        let (view, rule) = View::facing(&v, &f, &poses, 1);
        assert_eq!(rule, FrontRule::Motion);
        let eye = view.eye();
        let towards = eye[0] * dir[0] + eye[1] * dir[1] + eye[2] * dir[2];
        // A three-quarter view (30° around, 15° up) of the front: cos 30° · cos 15° = 0.84.
        assert!(towards > 0.8, "{dir:?}: eye {eye:?}");
    }
    // Without motion the default azimuth stays.
    let (view, rule) = View::facing(&v, &f, &[v.clone()], 1);
    assert_eq!((rule, view.azimuth_deg), (FrontRule::Default, 30.0));

    // An open surface (a relief seen from −x, say a scanned face): its side, with no poses.
    let (mut open_v, mut open_f) = (Vec::new(), Vec::new());
    for i in 0..4 {
        for j in 0..4 {
            let bump = if (i, j) == (1, 2) { -0.2 } else { 0.0 };
            open_v.push([bump, i as f64, j as f64]);
        }
    }
    for i in 0..3 {
        for j in 0..3 {
            let a = i * 4 + j;
            // Wound so that the normals point to −x.
            open_f.push([a, a + 1, a + 4]);
            open_f.push([a + 1, a + 5, a + 4]);
        }
    }
    let (view, rule) = View::facing(&open_v, &open_f, &[], 1);
    assert_eq!(rule, FrontRule::OpenSide);
    assert!(view.eye()[0] < -0.8, "{:?}", view.eye());
}

#[test]
fn an_error_bound_is_a_labelled_line_on_its_own_axis_and_counts_the_frames_over_it() {
    let errors: Vec<FrameError> = (0..10)
        .map(|k| FrameError {
            rms: 0.1 + 0.02 * k as f64,
            max: 1.0 + 0.3 * k as f64,
            kg: 0.0,
        })
        .collect();
    // A bound exactly at each curve's peak: the line passes through the peak of its curve.
    for (kind, peak, series) in [
        (ErrorKind::Rms, errors[9].rms, "RMS (left axis)"),
        (ErrorKind::Max, errors[9].max, "max (right axis)"),
    ] {
        let mut plot = error_plot(&errors);
        mark_bound(
            &mut plot,
            &ErrorBound {
                percent: peak,
                kind,
            },
        );
        let svg = plot_svg(&plot);
        let line = svg
            .lines()
            .find(|l| l.contains("class=\"marker\""))
            .expect("bound line");
        let y1: f64 = attr(line, "y1").parse().unwrap();
        let poly = svg
            .lines()
            .find(|l| l.contains(&format!("data-name=\"{series}\"")))
            .expect("series");
        let top = attr(poly, "points")
            .split(' ')
            .map(|p| p.split(',').nth(1).unwrap().parse::<f64>().unwrap())
            .fold(f64::INFINITY, f64::min);
        assert!(
            (y1 - top).abs() < 0.02,
            "{kind:?}: line at {y1}, peak at {top}"
        );
        // Named in the legend row above the data, and labelled at the line.
        let legend = svg
            .lines()
            .filter(|l| l.contains("class=\"legend\""))
            .collect::<Vec<_>>();
        assert!(legend.iter().any(|l| l.contains("bound")), "{legend:?}");
        assert!(svg.contains("class=\"marker-label\""));
    }

    // In a report: the frames above the bound are listed and counted on the page.
    let dir = tempfile::tempdir().unwrap();
    let (file, source) = fitted_faerie(dir.path());
    let rms: Vec<f64> = file.summary["per_frame"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["rms"].as_f64().unwrap())
        .collect();
    let mut sorted = rms.clone();
    sorted.sort_by(f64::total_cmp);
    let bound = sorted[sorted.len() * 3 / 4];
    let options = ReportOptions {
        error_bound: Some(ErrorBound {
            percent: bound,
            kind: ErrorKind::Rms,
        }),
        ..small()
    };
    let out = dir.path().join("r");
    let summary = write_report(&file, Some(&source), &options, &out).unwrap();
    let over = summary.frames_over_bound.expect("counted");
    // The report measures again (f32 cages): compare away from the bound.
    for (k, &e) in rms.iter().enumerate() {
        if (e - bound).abs() > 1e-6 * bound {
            assert_eq!(over.contains(&k), e > bound, "frame {k}: {e} vs {bound}");
        }
    }
    assert!(
        !over.is_empty() && over.len() < rms.len() / 2,
        "{}",
        over.len()
    );
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(
        html.contains(&format!("{} of {}", over.len(), rms.len())) && html.contains("RMS bound"),
        "page counts the frames over the bound"
    );
}

/// The value of attribute `name` in one SVG element's line.
fn attr<'a>(line: &'a str, name: &str) -> &'a str {
    let key = format!(" {name}=\"");
    let start = line.find(&key).expect("attribute") + key.len();
    let rest = &line[start..];
    &rest[..rest.find('"').unwrap()]
}
