//! `.cgz`: compression of a CageR result with a controllable error bound.
//!
//! A frame is decoded as `x_k = Φ · C̃_k + R_k(B · a_k)`:
//!
//! * `Φ` (n × m) the mean value coordinates of the decoded rest mesh w.r.t. the rest cage,
//!   recomputed by the decoder (never stored);
//! * `C̃_k` (m × 3) the cage of frame k, quantised on one grid of `bits` bits, each coordinate
//!   trajectory transformed along time by a reversible integer CDF 5/3 wavelet, zstd-coded;
//! * an optional residual layer: a basis `B` (3n × r) and per-frame coefficients `a_k` (r), both
//!   quantised, expressed in per-vertex frames `R_k` that move with the base mesh `Φ · C̃_k`
//!   ([`ResidualFrame::Local`]) or in world axes. The encoder grows r, component by component in
//!   the order of the residual's singular values, until the error bound holds on every frame, then
//!   decodes its own output and measures every frame again before anything is written.
//!
//! The rest mesh is stored as connectivity plus positions on a recorded grid (`rest_bits`), the
//! rest cage exactly. `docs/codec.md` specifies the bytes; [`Decoder`] reads them with every count
//! checked against the data actually present, and produces frames a block at a time (memory
//! O(n·(m + r)), independent of the number of frames).

mod baseline;
mod bits;
mod decode;
mod encode;
mod error;
mod format;
mod local;
mod payload;
mod pc2;
pub mod wavelet;

pub use baseline::{pca_frames, PcaBaseline};
pub use decode::{Decoder, BLOCK};
pub use encode::{
    compress, compress_to_file, CodecInput, CodecTimes, CompressReport, SectionBytes,
};
pub use error::CodecError;
pub use format::{CGZ_MAGIC, CGZ_VERSION};
pub use payload::Residual;
pub use pc2::{write_obj_frames, write_pc2};

use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// How the error bound is measured on each frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum ErrorKind {
    /// RMS vertex distance, % of the rest bounding-box diagonal.
    #[default]
    Rms,
    /// Largest vertex distance, % of the rest bounding-box diagonal.
    Max,
}

impl std::str::FromStr for ErrorKind {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "rms" => Ok(ErrorKind::Rms),
            "max" => Ok(ErrorKind::Max),
            _ => Err(format!("unknown error kind '{s}': expected rms or max")),
        }
    }
}

impl std::fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ErrorKind::Rms => "rms",
            ErrorKind::Max => "max",
        })
    }
}

/// Coordinates of the residual layer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum ResidualFrame {
    /// World axes.
    World = 0,
    /// Per-vertex frames (tangent, bitangent, normal) of the base mesh Φ · C̃_k: a displacement
    /// that rides on a moving limb keeps its coordinates, so fewer components are needed.
    #[default]
    Local = 1,
}

impl std::str::FromStr for ResidualFrame {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "world" => Ok(ResidualFrame::World),
            "local" => Ok(ResidualFrame::Local),
            _ => Err(format!(
                "unknown residual frame '{s}': expected local or world"
            )),
        }
    }
}

/// Parameters of [`compress`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CompressOptions {
    /// Bits per cage coordinate (4 to 24): the cage grid has 2^bits − 1 steps across the largest
    /// extent of all cages.
    pub bits: u32,
    /// Bits per rest-mesh coordinate (8 to 30), same construction over the rest mesh.
    pub rest_bits: u32,
    /// Error bound in % of the rest bounding-box diagonal, held on every frame; `None`: cage only.
    pub max_error: Option<f64>,
    /// What the bound measures.
    pub error_kind: ErrorKind,
    /// Bits per residual basis value and per coefficient (4 to 24), each component scaled to its
    /// largest magnitude.
    pub residual_bits: u32,
    /// Coordinates of the residual layer.
    pub residual_frame: ResidualFrame,
    /// Largest residual rank allowed (`None`: the number of frames).
    pub max_rank: Option<usize>,
    /// zstd level (1 to 22).
    pub level: i32,
    /// The cage coordinates of Φ (those of the `.cager` file being compressed); stored in the
    /// file's META when not MVC, so that the decoder rebuilds the same Φ.
    #[serde(default)]
    pub coords: crate::coords::Coordinates,
}

impl Default for CompressOptions {
    fn default() -> Self {
        CompressOptions {
            bits: 14,
            rest_bits: 20,
            max_error: None,
            error_kind: ErrorKind::Rms,
            residual_bits: 10,
            residual_frame: ResidualFrame::Local,
            max_rank: None,
            level: 19,
            coords: crate::coords::Coordinates::MeanValue,
        }
    }
}

impl CompressOptions {
    /// Checks every field; the message names the option and its accepted range.
    pub fn validate(&self) -> Result<()> {
        let range = |name: &str, v: u32, lo: u32, hi: u32| {
            if (lo..=hi).contains(&v) {
                Ok(())
            } else {
                Err(Error::Invalid(format!(
                    "{name} = {v} is out of range: expected {lo} to {hi}"
                )))
            }
        };
        range("bits", self.bits, 4, 24)?;
        range("rest bits", self.rest_bits, 8, 30)?;
        range("residual bits", self.residual_bits, 4, 24)?;
        if !(1..=22).contains(&self.level) {
            return Err(Error::Invalid(format!(
                "zstd level = {} is out of range: expected 1 to 22",
                self.level
            )));
        }
        if let Some(e) = self.max_error {
            if !(e.is_finite() && e > 0.0) {
                return Err(Error::Invalid(format!(
                    "max error = {e} %: the bound must be a positive, finite percentage of the diagonal"
                )));
            }
        }
        Ok(())
    }
}

/// Parses an error bound written as `0.2%` or `0.2` (percent of the diagonal).
pub fn parse_percent(s: &str) -> Result<f64> {
    let t = s.trim();
    let t = t.strip_suffix('%').unwrap_or(t).trim();
    let v: f64 = t.parse().map_err(|_| {
        Error::Invalid(format!(
            "'{s}' is not a percentage: expected a number such as 0.2 or 0.2%"
        ))
    })?;
    if !(v.is_finite() && v > 0.0) {
        return Err(Error::Invalid(format!(
            "'{s}': the bound must be a positive, finite percentage of the diagonal"
        )));
    }
    Ok(v)
}

/// Metadata stored in the `META` section (JSON).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CgzMeta {
    /// Writer name and version.
    pub created_by: String,
    /// One name per frame (file stems, used to name decompressed files).
    pub frame_names: Vec<String>,
    /// The unit of every error figure: bounding-box diagonal of the rest mesh as given.
    pub diagonal: f64,
    /// The bound the file was made to (% of the diagonal), if any.
    pub max_error: Option<f64>,
    pub max_error_kind: ErrorKind,
    /// Encoder settings.
    pub bits: u32,
    pub rest_bits: u32,
    pub residual_bits: u32,
    /// Worst per-frame RMS and max error against the frames given to the encoder, measured on the
    /// decoder's output, % of the diagonal.
    pub worst_rms: f64,
    pub worst_max: f64,
    /// The cage coordinates of Φ and their parameters when not MVC (version 2); absent means
    /// MVC, as in every version 1 file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coordinates: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coordinate_params: Option<serde_json::Value>,
}

impl CgzMeta {
    /// The coordinates the file names (MVC when it names none).
    pub fn coords(&self) -> Result<crate::coords::Coordinates> {
        match &self.coordinates {
            None => Ok(crate::coords::Coordinates::MeanValue),
            Some(name) => crate::coords::Coordinates::from_stored(
                name,
                self.coordinate_params
                    .as_ref()
                    .unwrap_or(&serde_json::Value::Null),
            ),
        }
    }
}
