//! `cager compress` and `cager decompress`: .cager (or frames + cage) → .cgz → frames.

use super::{open_frames_with, print_json, FrameInputArgs, SolverArgs};
use crate::device::PhiFrom;
use crate::progress;
use anyhow::{bail, Context, Result};
use cager::codec::{
    compress_to_file, parse_percent, write_obj_frames, write_pc2, CodecInput, CompressOptions,
    Decoder, ErrorKind, ResidualFrame,
};
use cager::container::CagerFile;
use cager::coords::Coordinates;
use cager::io::{read_mesh, FrameSource, OutputKind};
use cager::pipeline::{fit_sequence, reconstruct_block};
use cager::{Point, TriMesh};
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args, Debug)]
pub struct CompressArgs {
    /// A .cager file; omit it to fit in one step from --frames and --cage.
    pub input: Option<PathBuf>,
    /// The captured frames (folder, MD2 or list of files): the reference the bound is measured
    /// against. With a .cager input and no --frames: the frames the .cager was fitted to, when
    /// it names them and they are still there; otherwise the .cager reconstruction.
    #[arg(long, num_args = 1..)]
    pub frames: Vec<PathBuf>,
    #[command(flatten)]
    pub frame_input: FrameInputArgs,
    /// The rest cage for the one-step form (a closed mesh file).
    #[arg(long)]
    pub cage: Option<String>,
    /// The .cgz file to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Error bound on every frame, % of the rest bounding-box diagonal (e.g. 0.2% or 0.2).
    #[arg(long, value_parser = parse_bound)]
    pub max_error: Option<f64>,
    /// What the bound measures per frame: rms or max vertex distance.
    #[arg(long, default_value = "rms")]
    pub max_error_kind: ErrorKind,
    /// Bits per cage coordinate (4 to 24).
    #[arg(long, default_value_t = CompressOptions::default().bits)]
    pub bits: u32,
    /// Bits per residual basis value and coefficient (4 to 24).
    #[arg(long, default_value_t = CompressOptions::default().residual_bits)]
    pub residual_bits: u32,
    /// Coordinates of the residual layer: local (frames moving with the cage) or world.
    #[arg(long, default_value = "local")]
    pub residual_frame: ResidualFrame,
    /// Largest residual rank allowed (default: the number of frames).
    #[arg(long)]
    pub max_rank: Option<usize>,
    /// Bits per rest-mesh coordinate (8 to 30).
    #[arg(long, default_value_t = CompressOptions::default().rest_bits)]
    pub rest_bits: u32,
    /// zstd level (1 to 22).
    #[arg(long, default_value_t = CompressOptions::default().level)]
    pub level: i32,
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Print the report as JSON (no progress bar).
    #[arg(long)]
    pub json: bool,
}

fn parse_bound(s: &str) -> std::result::Result<f64, String> {
    parse_percent(s).map_err(|e| e.to_string())
}

#[derive(Args, Debug)]
pub struct DecompressArgs {
    /// The .cgz file.
    pub input: PathBuf,
    /// Output: a folder (obj, one file per frame, created if missing) or a .pc2 file.
    #[arg(short, long)]
    pub output: PathBuf,
    /// obj (one OBJ per frame) or pc2 (Blender point cache, one file).
    #[arg(long, default_value = "obj")]
    pub format: String,
    /// Print the summary as JSON (no progress bar).
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub device: super::ProductDeviceArgs,
}

/// Rest mesh, rest cage, cages, reference frames, names, the coordinates of Φ.
type Loaded = (
    TriMesh,
    TriMesh,
    Vec<Vec<Point>>,
    Vec<Vec<Point>>,
    Vec<String>,
    Coordinates,
);

fn read_frames(a: &CompressArgs, n: usize, count: usize) -> Result<Vec<Vec<Point>>> {
    read_source(
        &open_frames_with(&a.frames, &a.frame_input.options())?,
        a.json,
        n,
        count,
    )
}

fn read_source(
    source: &FrameSource,
    quiet: bool,
    n: usize,
    count: usize,
) -> Result<Vec<Vec<Point>>> {
    if source.len() != count {
        bail!(
            "{} frames given, the cage sequence has {count}",
            source.len()
        );
    }
    let bar = progress::bar(count, "reading", quiet);
    let frames = cager::par_map_in_order(0..count, |k| {
        let x = source.read_frame(k)?.vertices;
        bar.inc(1);
        if x.len() != n {
            bail!(
                "frame {k} ({}) has {} vertices, the rest mesh has {n}",
                source.frame_name(k),
                x.len()
            );
        }
        Ok(x)
    })?;
    bar.finish_and_clear();
    Ok(frames)
}

fn load(a: &CompressArgs) -> Result<Loaded> {
    if let Some(input) = &a.input {
        if a.cage.is_some() {
            bail!("--cage is for the one-step form: give either a .cager file or --frames with --cage");
        }
        let f = CagerFile::read(input)?;
        let h = f.header.clone();
        let coords = a.solver.coords.of_file(&h, input)?;
        let cages: Vec<Vec<Point>> = (0..f.frame_count()).map(|k| f.cage_f64(k)).collect();
        let stored = h.source.as_ref().filter(|_| a.frames.is_empty()).map(|s| {
            let path = PathBuf::from(s);
            (FrameSource::open(&path), path)
        });
        let frames = if let Some((Ok(source), path)) = &stored {
            eprintln!(
                "reference frames: {} (named by {}; --frames overrides)",
                path.display(),
                input.display()
            );
            read_source(source, a.json, h.rest_mesh.vertices.len(), cages.len()).with_context(
                || format!("the frames {} named by {}", path.display(), input.display()),
            )?
        } else if a.frames.is_empty() {
            if let Some((Err(e), path)) = &stored {
                eprintln!(
                    "note: the frames {} named by {} cannot be read ({e})",
                    path.display(),
                    input.display()
                );
            }
            eprintln!(
                "note: no captured frames (give --frames): the error bound is measured against \
                 the .cager reconstruction, so no residual layer is needed"
            );
            let phi = h.rest_coordinates()?;
            cages
                .chunks(16)
                .flat_map(|c| reconstruct_block(&phi, c))
                .collect()
        } else {
            read_frames(a, h.rest_mesh.vertices.len(), cages.len())?
        };
        return Ok((
            h.rest_mesh,
            h.rest_cage,
            cages,
            frames,
            h.frame_names,
            coords,
        ));
    }
    let Some(cage) = &a.cage else {
        bail!("no input: give a .cager file, or --frames DIR with --cage CAGE.obj");
    };
    if a.frames.is_empty() {
        bail!("--cage needs --frames: the one-step form fits the frames first");
    }
    if cage == "auto" {
        bail!("--cage auto is not available in this build: pass a cage file (e.g. made with a cage generator)");
    }
    let source = open_frames_with(&a.frames, &a.frame_input.options())?;
    let cage_path = PathBuf::from(cage);
    let cage_mesh = read_mesh(&cage_path)?;
    let bar = progress::bar(source.len(), "fitting", a.json);
    let mut cages = Vec::with_capacity(source.len());
    let (fitted, report) = fit_sequence(
        &source,
        cage_mesh,
        cage,
        &a.solver.sequence_options()?,
        &|done, _| bar.set_position(done as u64),
        &mut |_, c| {
            cages.push(c.to_vec());
            Ok(())
        },
    )
    .context("fit failed")?;
    bar.finish_and_clear();
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    let frames = read_frames(a, fitted.rest_mesh.vertices.len(), cages.len())?;
    let names = (0..source.len()).map(|k| source.frame_name(k)).collect();
    Ok((
        fitted.rest_mesh,
        fitted.rest_cage,
        cages,
        frames,
        names,
        a.solver.coords.coordinates(),
    ))
}

pub fn compress(a: CompressArgs) -> Result<()> {
    let mut options = CompressOptions {
        bits: a.bits,
        rest_bits: a.rest_bits,
        max_error: a.max_error,
        error_kind: a.max_error_kind,
        residual_bits: a.residual_bits,
        residual_frame: a.residual_frame,
        max_rank: a.max_rank,
        level: a.level,
        coords: Coordinates::MeanValue,
    };
    options.validate()?;
    let mut inputs = a.frames.clone();
    inputs.extend(a.cage.iter().map(PathBuf::from));
    if let Some(input) = &a.input {
        inputs.extend(super::cager_inputs(input, &CagerFile::read(input)?));
    }
    super::check_output(&a.output, OutputKind::File, &inputs)?;
    let (mesh, cage, cages, frames, names, coords) = load(&a)?;
    options.coords = coords;
    let input = CodecInput {
        rest_mesh: &mesh,
        rest_cage: &cage,
        cages: &cages,
        frames: &frames,
        frame_names: &names,
    };
    let bar = progress::bar(cages.len(), "compressing", a.json);
    let report = compress_to_file(&input, &options, &a.output, &|stage, done, total| {
        bar.set_message(stage.to_string());
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    })
    .with_context(|| format!("compression failed; {} was not written", a.output.display()))?;
    bar.finish_and_clear();
    if a.json {
        return print_json(&report);
    }
    let r = &report;
    outln!("wrote {}", a.output.display())?;
    let row = |k: &str, v: String| outln!("  {k:<28} {v}");
    row(
        "mesh / cage / frames",
        format!("{} / {} / {}", r.mesh_vertices, r.cage_vertices, r.frames),
    )?;
    row(
        "bound",
        match r.options.max_error {
            Some(e) => format!("{e} % of the diagonal ({} per frame)", r.options.error_kind),
            None => "none (cage only)".into(),
        },
    )?;
    row(
        "cage alone",
        format!(
            "worst frame RMS {:.4} %, max {:.4} %",
            r.cage_only.worst_frame_rms, r.cage_only.max
        ),
    )?;
    row("residual rank", r.residual_rank.to_string())?;
    row(
        "decoded error",
        format!(
            "RMS {:.4} %, max {:.4} %, KG {:.4}, worst frame {} {:.4} %",
            r.error.rms, r.error.max, r.error.kg, r.options.error_kind, r.worst_frame_error
        ),
    )?;
    row(
        "size",
        format!(
            "{} bytes: {:.3} bits per vertex per frame (cages {:.3}, residual {:.3}), {:.1}x smaller than float32",
            r.bytes.total, r.bits_per_vertex_per_frame, r.bpvf_cages, r.bpvf_residual, r.ratio_to_float32
        ),
    )?;
    row(
        "paper's ratio",
        format!(
            "{:.2} % (cage + rest floats vs frame floats, before entropy coding)",
            100.0 * r.paper_compression.ratio
        ),
    )?;
    row(
        "time",
        format!(
            "coordinates {:.3} s, encode {:.3} s, verify {:.3} s ({:.0} fps), total {:.3} s",
            r.times.coordinates, r.times.encode, r.times.verify, r.decode_fps, r.times.total
        ),
    )?;
    Ok(())
}

#[derive(Serialize)]
struct DecompressSummary {
    output: PathBuf,
    format: String,
    frames: usize,
    vertices: usize,
    residual_rank: usize,
    /// Reading, validating and computing Φ.
    open_seconds: f64,
    /// Decoding and writing every frame.
    write_seconds: f64,
    frames_per_second: f64,
    /// With `--top-k`: what the sparse Φ costs (absent without it).
    #[serde(skip_serializing_if = "Option::is_none")]
    top_k: Option<cager::coords::TopKReport>,
}

pub fn decompress(a: DecompressArgs) -> Result<()> {
    if a.format != "obj" && a.format != "pc2" {
        bail!("unknown format '{}': expected obj or pc2", a.format);
    }
    let kind = match a.format.as_str() {
        "pc2" => OutputKind::File,
        _ => OutputKind::Folder,
    };
    super::check_output(&a.output, kind, std::slice::from_ref(&a.input))?;
    let t0 = Instant::now();
    // Mean value Φ is computed on the GPU itself (the host never holds it); other coordinates
    // are computed on the host and uploaded.
    let device = a.device.device;
    let top_k = a.device.checked_top_k()?;
    let mut top_report = None;
    let mut dec = Decoder::open_with(&a.input, &mut |coords, cage, mesh, cages| {
        if let Some(k) = top_k {
            let (top, report) = cager::coords::TopK::for_cages(coords, cage, mesh, cages, k)?;
            top_report = Some(report);
            return Ok(Some(Box::new(top) as Box<dyn cager::pipeline::CageProduct>));
        }
        match coords {
            Coordinates::MeanValue => device
                .cage_product(PhiFrom::MeanValue(cage, mesh))
                .map_err(|e| cager::Error::Invalid(format!("{e:#}"))),
            _ => Ok(None),
        }
    })?;
    if top_k.is_none() && dec.meta().coords()? != Coordinates::MeanValue {
        if let Some(p) = device.cage_product(PhiFrom::Host(dec.phi().context("Φ on the host")?))? {
            dec.set_product(p)?;
        }
    }
    let open_seconds = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let bar = progress::bar(dec.frame_count(), "decoding", a.json);
    let step = |done: usize, _| bar.set_position(done as u64);
    if a.format == "obj" {
        super::write_folder(&a.output, |work| Ok(write_obj_frames(&dec, work, &step)?))?;
    } else {
        write_pc2(&dec, &a.output, &step)?;
    }
    bar.finish_and_clear();
    let write_seconds = t1.elapsed().as_secs_f64();
    let s = DecompressSummary {
        output: a.output.clone(),
        format: a.format.clone(),
        frames: dec.frame_count(),
        vertices: dec.vertex_count(),
        residual_rank: dec.residual_rank(),
        open_seconds,
        write_seconds,
        frames_per_second: dec.frame_count() as f64 / write_seconds.max(1e-9),
        top_k: top_report,
    };
    if a.json {
        return print_json(&s);
    }
    if let Some(r) = &s.top_k {
        outln!("{r}")?;
    }
    outln!(
        "wrote {} frames ({} vertices, residual rank {}) to {} as {}: open {:.3} s, decode + write {:.3} s ({:.0} fps)",
        s.frames, s.vertices, s.residual_rank, s.output.display(), s.format, s.open_seconds, s.write_seconds, s.frames_per_second
    )?;
    Ok(())
}
