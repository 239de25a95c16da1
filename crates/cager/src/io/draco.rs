//! glTF primitives compressed with `KHR_draco_mesh_compression`, decoded with draco-core (a
//! pure-Rust port of Google's reference decoder): the accessors a primitive takes from its Draco
//! stream (POSITION, JOINTS_0, WEIGHTS_0, the indices) become plain packed bytes that the
//! glTF reader then reads like any buffer view.

use std::collections::hash_map::Entry;
use std::collections::HashMap;

use draco_core::{
    DataType as DracoType, DecodeLimits, DecoderBuffer, ErrorKind, Mesh, MeshDecoder,
};
use gltf::accessor::{DataType, Dimensions};
use gltf::mesh::{Mode, Semantic};
use serde_json::Value;

use super::gltf::Accessors;
use crate::Result;

/// Name of the extension in the glTF JSON.
pub(crate) const EXT: &str = "KHR_draco_mesh_compression";

/// Largest total size of the attribute values one stream may decode to (all of its attributes,
/// also those cager does not read). draco-core's own budget already refuses an allocation the
/// stream's bytes cannot back; this is the ceiling on an honest but absurd stream.
const MAX_DECODED_BYTES: u64 = 1 << 30;

/// The attributes cager reads from a Draco stream (others, such as normals and texture
/// coordinates, are decoded by the stream but not used).
const SEMANTICS: [(&str, Semantic); 3] = [
    ("POSITION", Semantic::Positions),
    ("JOINTS_0", Semantic::Joints(0)),
    ("WEIGHTS_0", Semantic::Weights(0)),
];

/// Where a decoded accessor came from: (buffer view of the stream, Draco attribute id, or
/// `None` for the indices).
type Origin = (usize, Option<u64>);

/// Names `origin` in errors.
fn source(origin: &Origin) -> String {
    match origin.1 {
        Some(id) => format!("Draco attribute {id} of buffer view {}", origin.0),
        None => format!("the triangles of buffer view {}", origin.0),
    }
}

/// The bytes of every accessor that a Draco-compressed primitive takes from its stream, tightly
/// packed in the accessor's own type and component type, by accessor index.
///
/// Each stream (buffer view) is decoded once, however many primitives share it. The accessor
/// must agree with what the stream decodes: its count with the decoded points (3 × faces for
/// the indices), its type with the attribute's components, its componentType with the
/// attribute's data type (positions come back dequantised as floats, as the extension
/// requires of the accessor). Errors name the mesh, the primitive and what differs.
pub(super) fn decode_accessors(
    json: &Value,
    doc: &gltf::Document,
    acc: &Accessors,
) -> Result<HashMap<usize, Vec<u8>>> {
    let mut out: HashMap<usize, Vec<u8>> = HashMap::new();
    let mut origins: HashMap<usize, Origin> = HashMap::new();
    let mut streams: HashMap<usize, Mesh> = HashMap::new();
    for mesh in doc.meshes() {
        for prim in mesh.primitives() {
            let pointer = format!(
                "/meshes/{}/primitives/{}/extensions/{EXT}",
                mesh.index(),
                prim.index()
            );
            let Some(ext) = json.pointer(&pointer) else {
                continue;
            };
            let what = format!("mesh {} primitive {} ({EXT})", mesh.index(), prim.index());
            let err = |m: String| acc.err(format!("{what}: {m}"));
            if prim.mode() != Mode::Triangles {
                // The reader refuses the mode itself, with its own message.
                continue;
            }
            let view = ext
                .get("bufferView")
                .and_then(Value::as_u64)
                .and_then(|v| doc.views().nth(usize::try_from(v).ok()?))
                .ok_or_else(|| {
                    err(format!(
                        "bufferView is {}, expected the index of one of the file's {} buffer views",
                        ext.get("bufferView").unwrap_or(&Value::Null),
                        doc.views().count()
                    ))
                })?;
            let ids = ext
                .get("attributes")
                .and_then(Value::as_object)
                .ok_or_else(|| err("attributes is missing or not an object".into()))?;
            let indices = prim
                .indices()
                .ok_or_else(|| err("no indices accessor: the decoded faces need one".into()))?;
            let positions = prim
                .get(&Semantic::Positions)
                .ok_or_else(|| err("no POSITION attribute".into()))?;
            let stream: &Mesh = match streams.entry(view.index()) {
                Entry::Occupied(o) => o.into_mut(),
                Entry::Vacant(slot) => {
                    let data = acc.view_bytes(&view, &what)?;
                    let limits = DecodeLimits::default()
                        .with_max_points(positions.count() as u64)
                        .with_max_faces((indices.count() / 3) as u64)
                        .with_max_decoded_bytes(MAX_DECODED_BYTES);
                    let decoded = decode(data, limits).map_err(|m| {
                        err(format!(
                            "buffer view {} ({} bytes) does not decode: {m}",
                            view.index(),
                            data.len()
                        ))
                    })?;
                    slot.insert(decoded)
                }
            };
            let mut wanted = vec![(indices.clone(), (view.index(), None))];
            for (name, semantic) in SEMANTICS {
                let (Some(a), Some(id)) = (prim.get(&semantic), ids.get(name)) else {
                    continue;
                };
                let id = id.as_u64().ok_or_else(|| {
                    err(format!(
                        "attributes.{name} is {id}, expected a Draco attribute id"
                    ))
                })?;
                wanted.push((a, (view.index(), Some(id))));
            }
            for (a, origin) in wanted {
                match origins.get(&a.index()) {
                    Some(o) if *o == origin => continue,
                    Some(o) => {
                        return Err(err(format!(
                            "accessor {} is decoded from {} and from {}: an accessor of a \
                             Draco primitive has one source",
                            a.index(),
                            source(o),
                            source(&origin)
                        )))
                    }
                    None => {}
                }
                let bytes = match origin.1 {
                    None => index_bytes(stream, &a),
                    Some(id) => attribute_bytes(stream, id, &a),
                }
                .map_err(|m| err(format!("accessor {}: {m}", a.index())))?;
                origins.insert(a.index(), origin);
                out.insert(a.index(), bytes);
            }
        }
    }
    Ok(out)
}

/// Decodes one Draco stream into a mesh within `limits`.
///
/// draco-core forbids unsafe code and checks its reads, but a corrupt stream could still reach
/// an index or arithmetic panic in a decoder path; `catch_unwind` turns any such panic into an
/// error, so a hostile file never aborts the caller.
fn decode(data: &[u8], limits: DecodeLimits) -> std::result::Result<Mesh, String> {
    std::panic::catch_unwind(|| {
        let mut mesh = Mesh::new();
        MeshDecoder::new()
            .decode(&mut DecoderBuffer::new(data).with_limits(limits), &mut mesh)
            .map(|()| mesh)
            .map_err(|e| match e.kind() {
                ErrorKind::LimitExceeded => {
                    format!("{e}: the stream holds more than its accessors declare")
                }
                _ => format!("{e} (corrupt, truncated or not a Draco mesh)"),
            })
    })
    .unwrap_or_else(|_| Err("the Draco decoder failed on corrupt data".into()))
}

/// The glTF component type of a Draco data type, for those glTF has.
fn gltf_type(t: DracoType) -> Option<DataType> {
    Some(match t {
        DracoType::Int8 => DataType::I8,
        DracoType::Uint8 => DataType::U8,
        DracoType::Int16 => DataType::I16,
        DracoType::Uint16 => DataType::U16,
        DracoType::Uint32 => DataType::U32,
        DracoType::Float32 => DataType::F32,
        _ => return None,
    })
}

/// Attribute `id` of `mesh`, one value per decoded point, as the packed bytes of accessor `a`.
fn attribute_bytes(
    mesh: &Mesh,
    id: u64,
    a: &gltf::Accessor,
) -> std::result::Result<Vec<u8>, String> {
    let att = u32::try_from(id)
        .ok()
        .and_then(|id| mesh.attribute_by_unique_id(id))
        .ok_or_else(|| {
            format!(
                "Draco attribute id {id} is not in the stream (it has {} attributes)",
                mesh.num_attributes()
            )
        })?;
    let n = mesh.num_points();
    let comps = usize::from(att.num_components());
    let data_type = gltf_type(att.data_type());
    if a.count() != n || comps != a.dimensions().multiplicity() || data_type != Some(a.data_type())
    {
        return Err(format!(
            "the accessor is {} {:?} {:?}, the Draco attribute decodes to {n} elements of {comps} {:?}",
            a.count(),
            a.dimensions(),
            a.data_type(),
            att.data_type()
        ));
    }
    let elem = comps * att.data_type().byte_length();
    let stride = usize::try_from(att.byte_stride()).unwrap_or(0);
    if stride != elem {
        return Err(format!(
            "the Draco attribute has a stride of {stride} bytes for {elem}-byte values"
        ));
    }
    let mut out = vec![0u8; n * elem];
    for (p, row) in out.chunks_exact_mut(elem).enumerate() {
        let value = att.mapped_index(draco_core::PointIndex(p as u32)).0 as usize;
        if !att.buffer().try_read(value * stride, row) {
            return Err(format!(
                "point {p} maps to value {value}, past the attribute's {} values",
                att.size()
            ));
        }
    }
    Ok(out)
}

/// The decoded faces of `mesh` as the packed bytes of the scalar index accessor `a`.
fn index_bytes(mesh: &Mesh, a: &gltf::Accessor) -> std::result::Result<Vec<u8>, String> {
    let faces = mesh.faces();
    let size = a.data_type().size();
    if a.dimensions() != Dimensions::Scalar
        || !matches!(a.data_type(), DataType::U8 | DataType::U16 | DataType::U32)
        || a.count() != 3 * faces.len()
    {
        return Err(format!(
            "the indices accessor is {} {:?} {:?}, the Draco stream decodes {} triangles \
             (expected {} unsigned integer scalars)",
            a.count(),
            a.dimensions(),
            a.data_type(),
            faces.len(),
            3 * faces.len()
        ));
    }
    let max = (1u64 << (8 * size)) - 1;
    let mut out = Vec::with_capacity(a.count() * size);
    for (f, face) in faces.iter().enumerate() {
        for p in face {
            let i = u64::from(p.0);
            if i >= mesh.num_points() as u64 || i > max {
                return Err(format!(
                    "triangle {f} refers to point {i}: the stream has {} points, a {:?} index holds up to {max}",
                    mesh.num_points(),
                    a.data_type()
                ));
            }
            out.extend_from_slice(&p.0.to_le_bytes()[..size]);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn garbage_and_empty_streams_are_errors() {
        let limits = DecodeLimits::default();
        assert!(decode(&[], limits).is_err());
        assert!(decode(b"DRACO\x02\x02\x01\x01\x00\x00", limits).is_err());
        let e = decode(&[0xff; 64], limits).unwrap_err();
        assert!(e.contains("corrupt"), "{e}");
    }
}
