//! `cager`: the command-line face of the cager library. Argument parsing, progress and
//! printing only; every computation lives in the library.

// First: its macros (`outln!`, `out!`) serve the modules below.
#[macro_use]
mod stdout;
mod commands;
mod device;
mod progress;
mod summary;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "cager",
    version,
    about = "Cage-based reverse engineering of animated 3D meshes (CageR)",
    long_about = "Fits a smoothly varying cage sequence to a captured mesh sequence (same vertices every \
                  frame), so that each frame is reconstructed as Φ·cage from the rest mesh."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Fit one cage per frame to a mesh sequence and store the result as a .cager file.
    #[command(
        after_help = "Default: the soft split (--tau 0.1 --prior-weight 0.5) with a per-frame \
        pull toward the previous cage (--temporal 1); a tight cage is fitted by least squares.\n\
        Steadier cage for more error: --temporal 0 --smoothing S (fixed: S = 0.03..0.1; \
        --smoothing-rule estimated --smoothing 1 reads the strength from the data); \
        --prior-weight trades extent for error; --tau 0 is plain least squares."
    )]
    Fit(commands::fit::FitArgs),
    /// Write the reconstructed mesh of every frame (one file per frame, named like the input, or
    /// one .pc2 / .mdd / .glb / .usda animation).
    Reconstruct(commands::output::ReconstructArgs),
    /// Write the fitted cage of every frame (one OBJ per frame, or one .pc2 / .mdd / .glb / .usda
    /// animation).
    ExportCages(commands::output::ExportCagesArgs),
    /// Bring a cage animation edited in another tool (exported by export-cages) back into a
    /// new .cager file, and say what changed.
    ImportCages(commands::import::ImportCagesArgs),
    /// Convert an animation between the formats cager reads and writes (keeps vertex order
    /// and frame times).
    Convert(commands::convert::ConvertArgs),
    /// Print sizes, parameters and the error table of a .cager file.
    Info(commands::info::InfoArgs),
    /// Compute the cage coordinates Φ of points w.r.t. a cage, as a NumPy .npy (n × m, f64).
    Coords(commands::coords::CoordsArgs),
    /// Compress a .cager file (or frames + cage) to a .cgz file, with an optional error bound.
    Compress(commands::codec::CompressArgs),
    /// Decode a .cgz file to one OBJ per frame or a PC2 point cache.
    Decompress(commands::codec::DecompressArgs),
    /// Drive another mesh, placed inside the rest cage, with the cage sequence (one mesh per frame).
    Transfer(commands::transfer::TransferArgs),
    /// Blend key frames into new poses (linear or rotation-aware), mapped to the mesh through Φ.
    Interp(commands::interp::InterpArgs),
    /// Generate a checked cage around a mesh (or measure an existing cage with --measure).
    Cage(commands::cage::CageArgs),
    /// Run the whole pipeline on the embedded example (an MD2 character) and print the summary.
    Demo(commands::demo::DemoArgs),
    /// Write a visual report of a .cager file: PNG renders, SVG plots and an offline index.html.
    Report(commands::report::ReportCmdArgs),
    /// Serve a web page that plays a .cager fit and edits its cages (127.0.0.1 only).
    #[cfg(feature = "viewer")]
    View(commands::view::ViewArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Fit(a) => commands::fit::run(a),
        Command::Reconstruct(a) => commands::output::reconstruct(a),
        Command::ExportCages(a) => commands::output::export_cages(a),
        Command::ImportCages(a) => commands::import::run(a),
        Command::Convert(a) => commands::convert::run(a),
        Command::Info(a) => commands::info::run(a),
        Command::Coords(a) => commands::coords::run(a),
        Command::Compress(a) => commands::codec::compress(a),
        Command::Decompress(a) => commands::codec::decompress(a),
        Command::Transfer(a) => commands::transfer::run(a),
        Command::Interp(a) => commands::interp::run(a),
        Command::Cage(a) => commands::cage::run(a),
        Command::Demo(a) => commands::demo::run(a),
        Command::Report(a) => commands::report::run(a),
        #[cfg(feature = "viewer")]
        Command::View(a) => commands::view::run(a),
    };
    match result.and_then(|()| Ok(stdout::flush()?)) {
        Ok(()) => ExitCode::SUCCESS,
        // The reader of our stdout went away (`| head`): nothing to tell it, the work is done.
        Err(e)
            if e.downcast_ref::<stdout::StdoutError>()
                .is_some_and(stdout::StdoutError::is_closed_pipe) =>
        {
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {}", message(&e));
            ExitCode::FAILURE
        }
    }
}

/// The error and its causes on one line, each said once: a cause whose text an outer message
/// already contains is left out, and a context ending in the file that its cause starts with
/// ("cannot open the frames F" then "F: no such file") names the file once.
fn message(e: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if text.is_empty() || parts.iter().any(|p| p.contains(&text)) {
            continue;
        }
        if let (Some(last), Some((head, _))) = (parts.last_mut(), text.split_once(": ")) {
            if let Some(kept) = last.strip_suffix(head).filter(|k| k.ends_with(' ')) {
                *last = kept.trim_end().to_string();
            }
        }
        parts.push(text);
    }
    parts.join(": ")
}

#[cfg(test)]
mod tests {
    use super::message;

    #[test]
    fn error_chain_says_each_thing_once() {
        let io = std::io::Error::new(std::io::ErrorKind::NotFound, "No such file");
        let e = anyhow::Error::new(io).context("a.obj: No such file");
        assert_eq!(message(&e), "a.obj: No such file");
        let e = anyhow::anyhow!("nope/: no such file or folder")
            .context("cannot open the frames nope/");
        assert_eq!(
            message(&e),
            "cannot open the frames: nope/: no such file or folder"
        );
        // Distinct causes are all kept, outermost first.
        let e = anyhow::anyhow!("frame 3 has 9 vertices")
            .context("fit failed; x.cager was not written");
        assert_eq!(
            message(&e),
            "fit failed; x.cager was not written: frame 3 has 9 vertices"
        );
    }
}
