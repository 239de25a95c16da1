//! A small software rasteriser: an orthographic camera, z-buffered Gouraud-shaded triangles,
//! wireframe lines and dots, drawn into a supersampled canvas that is box-filtered down to an
//! 8-bit image (the anti-aliasing). No GPU, no system library: reports render anywhere.

use cager::geom::{add, cross, dot, scale, sub};
use cager::mesh::{bounding_box, bounding_box_diagonal};
use cager::{Error, Point, Result};

/// Linear RGB colour, each channel in [0, 1].
pub type Rgb = [f32; 3];

/// How the camera looks at the scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// The world axis that points up on screen (0 = x, 1 = y, 2 = z).
    pub up_axis: usize,
    /// Rotation about the up axis, degrees; 0 looks along −axis (up+1 mod 3), so y-up scenes
    /// are seen from +z and z-up scenes from +x.
    pub azimuth_deg: f64,
    /// Height of the eye above the horizontal plane, degrees.
    pub elevation_deg: f64,
}

impl View {
    /// A three-quarter view (30° around, 15° above) with the longest bounding-box side of
    /// `points` up: captured characters stand along their longest side.
    pub fn auto(points: &[Point]) -> View {
        let up_axis = bounding_box(points).map_or(1, |(lo, hi)| {
            (0..3)
                .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
                .unwrap_or(1)
        });
        View {
            up_axis,
            azimuth_deg: 30.0,
            elevation_deg: 15.0,
        }
    }
}

/// Which rule of [`View::facing`] chose the front.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrontRule {
    /// An open surface whose faces mostly face one side: that side.
    OpenSide,
    /// The side toward which the moving vertices reach from the rest pose.
    Motion,
    /// Neither gave a direction: the fixed default azimuth.
    Default,
}

impl FrontRule {
    /// A short sentence for captions and JSON.
    pub fn describe(self) -> &'static str {
        match self {
            FrontRule::OpenSide => "the side the rest mesh's faces mostly face (an open surface)",
            FrontRule::Motion => {
                "the side toward which the moving vertices reach from the rest pose"
            }
            FrontRule::Default => "no side stands out in the data: the default azimuth",
        }
    }
}

/// Degrees between the chosen front and the camera of the three-quarter view.
pub const THREE_QUARTER_DEG: f64 = 30.0;

impl View {
    /// A three-quarter view of the subject's front, the front read from the data, first rule
    /// that applies:
    ///
    /// 1. an open surface whose area-weighted face normals sum, in the horizontal plane, to over
    ///    10 % of its area faces that way (a scan seen from one side);
    /// 2. the side toward which the vertices move from the rest pose: per pose, the mean of the
    ///    displacements (each pose's centroid motion removed) weighted by their length, averaged
    ///    over the poses, when its horizontal part exceeds 0.1 % of the diagonal (knees, kicks
    ///    and reaching arms move forward; a body's back barely moves);
    /// 3. otherwise the default azimuth of [`View::auto`].
    ///
    /// * `vertices`  #V by 3 rest positions, `faces` #F by 3
    /// * `poses`     P posed copies of `vertices` (P may be 0), e.g. reconstructed frames
    /// * `up_axis`   the world axis drawn upward
    ///
    /// Returns the view (eye [`THREE_QUARTER_DEG`] around from the front, 15° up) and the rule.
    pub fn facing(
        vertices: &[Point],
        faces: &[[usize; 3]],
        poses: &[Vec<Point>],
        up_axis: usize,
    ) -> (View, FrontRule) {
        let up_axis = up_axis.min(2);
        let default = View {
            up_axis,
            azimuth_deg: THREE_QUARTER_DEG,
            elevation_deg: 15.0,
        };
        let (front, rule) = match open_side(vertices, faces, up_axis) {
            Some(d) => (d, FrontRule::OpenSide),
            None => match reach_direction(vertices, poses, up_axis) {
                Some(d) => (d, FrontRule::Motion),
                None => return (default, FrontRule::Default),
            },
        };
        let view = View {
            azimuth_deg: azimuth_of(front, up_axis) + THREE_QUARTER_DEG,
            ..default
        };
        (view, rule)
    }

    /// The eye direction (unit, from the scene toward the eye) this view looks from.
    pub fn eye(&self) -> Point {
        let (world_up, front, side) = horizontal_frame(self.up_axis.min(2));
        let (az, el) = (
            self.azimuth_deg.to_radians(),
            self.elevation_deg.to_radians(),
        );
        normalise(add(
            add(
                scale(front, el.cos() * az.cos()),
                scale(side, el.cos() * az.sin()),
            ),
            scale(world_up, el.sin()),
        ))
    }
}

/// The world up axis, the azimuth-0 direction and the azimuth-90° direction for `up_axis`.
fn horizontal_frame(up_axis: usize) -> (Point, Point, Point) {
    let mut world_up = [0.0; 3];
    world_up[up_axis] = 1.0;
    let mut front = [0.0; 3];
    front[(up_axis + 1) % 3] = 1.0;
    (world_up, front, cross(world_up, front))
}

/// Azimuth in degrees at which the eye lies along horizontal direction `d`.
fn azimuth_of(d: Point, up_axis: usize) -> f64 {
    let (_, front, side) = horizontal_frame(up_axis);
    dot(d, side).atan2(dot(d, front)).to_degrees()
}

/// `v` without its component along `up_axis`.
fn horizontal(mut v: Point, up_axis: usize) -> Point {
    v[up_axis] = 0.0;
    v
}

/// Rule 1 of [`View::facing`]: the horizontal sum of area-weighted normals, when it exceeds 10 %
/// of the area (a closed surface sums to zero).
fn open_side(vertices: &[Point], faces: &[[usize; 3]], up_axis: usize) -> Option<Point> {
    let (mut sum, mut area) = ([0.0; 3], 0.0);
    for t in faces
        .iter()
        .filter(|t| t.iter().all(|&i| i < vertices.len()))
    {
        let n = cross(
            sub(vertices[t[1]], vertices[t[0]]),
            sub(vertices[t[2]], vertices[t[0]]),
        );
        sum = add(sum, n);
        area += dot(n, n).sqrt();
    }
    let h = horizontal(sum, up_axis);
    (area > 0.0 && dot(h, h).sqrt() > 0.1 * area).then_some(h)
}

/// Rule 2 of [`View::facing`]: where the moving vertices reach, when it is over 0.1 % of the
/// diagonal.
fn reach_direction(vertices: &[Point], poses: &[Vec<Point>], up_axis: usize) -> Option<Point> {
    let n = vertices.len();
    let diag = bounding_box_diagonal(vertices);
    let centroid = |p: &[Point]| scale(p.iter().fold([0.0; 3], |a, &b| add(a, b)), 1.0 / n as f64);
    let rest_c = centroid(vertices);
    let mut sum = [0.0; 3];
    let mut counted = 0usize;
    for pose in poses.iter().filter(|p| p.len() == n && n > 0) {
        let c = centroid(pose);
        let (mut acc, mut weight) = ([0.0; 3], 0.0);
        for (p, r) in pose.iter().zip(vertices) {
            let d = sub(sub(*p, c), sub(*r, rest_c));
            let w = dot(d, d).sqrt();
            acc = add(acc, scale(d, w));
            weight += w;
        }
        if weight > 0.0 && weight.is_finite() {
            sum = add(sum, scale(acc, 1.0 / weight));
            counted += 1;
        }
    }
    if counted == 0 || diag.is_nan() || diag <= 0.0 {
        return None;
    }
    let h = horizontal(scale(sum, 1.0 / counted as f64), up_axis);
    (dot(h, h).sqrt() > 1e-3 * diag).then_some(h)
}

/// Orthographic camera that maps world points to pixel coordinates and a depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Unit screen axes in world space: right, up, and toward the eye.
    right: Point,
    up: Point,
    eye: Point,
    /// World point that lands in the centre of the image.
    centre: Point,
    /// Pixels per world unit.
    scale: f64,
    /// Target size in pixels.
    pub width: usize,
    pub height: usize,
}

impl Camera {
    /// A camera that frames `points` (all of them inside, `margin` of the image free around them).
    ///
    /// * `points`  the scene's points (e.g. mesh and cage vertices of everything to be drawn)
    /// * `view`    direction and up axis
    /// * `width`, `height`  image size in pixels
    /// * `margin`  fraction of each side left empty, in [0, 0.45]
    ///
    /// Errors if there are no points or they are not finite.
    pub fn framing(
        points: &[Point],
        view: &View,
        width: usize,
        height: usize,
        margin: f64,
    ) -> Result<Camera> {
        if points.is_empty() || !points.iter().flatten().all(|c| c.is_finite()) {
            return Err(Error::Invalid(
                "cannot frame the view: no points or a non-finite coordinate".into(),
            ));
        }
        if width == 0 || height == 0 || view.up_axis > 2 {
            return Err(Error::Invalid(format!(
                "cannot frame a {width} × {height} view with up axis {}",
                view.up_axis
            )));
        }
        let (world_up, _, _) = horizontal_frame(view.up_axis);
        let eye = view.eye();
        let right = normalise(cross(world_up, eye));
        let up = cross(eye, right);
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in points {
            let q = [dot(*p, right), dot(*p, up)];
            for k in 0..2 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
        }
        let margin = margin.clamp(0.0, 0.45);
        let usable = [
            width as f64 * (1.0 - 2.0 * margin),
            height as f64 * (1.0 - 2.0 * margin),
        ];
        let extent = [(hi[0] - lo[0]).max(1e-300), (hi[1] - lo[1]).max(1e-300)];
        let s = (usable[0] / extent[0]).min(usable[1] / extent[1]);
        let (cx, cy) = (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]));
        Ok(Camera {
            right,
            up,
            eye,
            centre: add(scale(right, cx), scale(up, cy)),
            scale: s,
            width,
            height,
        })
    }

    /// The same view for an image `factor` times larger in each direction (supersampling).
    pub fn scaled(&self, factor: usize) -> Camera {
        Camera {
            scale: self.scale * factor as f64,
            width: self.width * factor,
            height: self.height * factor,
            ..*self
        }
    }

    /// Pixel x (rightward), pixel y (downward) and depth (larger is farther) of world point `p`.
    pub fn project(&self, p: Point) -> [f64; 3] {
        let q = sub(p, self.centre);
        [
            0.5 * self.width as f64 + self.scale * dot(q, self.right),
            0.5 * self.height as f64 - self.scale * dot(q, self.up),
            -dot(q, self.eye),
        ]
    }

    /// Unit vector from the scene toward the eye.
    pub fn eye_direction(&self) -> Point {
        self.eye
    }

    /// Pixels per world unit.
    pub fn pixels_per_unit(&self) -> f64 {
        self.scale
    }

    /// A light from the upper left behind the eye, in world space (unit).
    fn light(&self) -> Point {
        normalise(add(
            add(self.eye, scale(self.up, 0.6)),
            scale(self.right, -0.4),
        ))
    }
}

/// A float colour buffer with a depth buffer, drawn into at (super)sampled resolution.
#[derive(Clone, Debug)]
pub struct Canvas {
    pub width: usize,
    pub height: usize,
    /// width × height colours, row-major from the top.
    pub colour: Vec<Rgb>,
    /// width × height depths (+∞ where nothing was drawn).
    pub depth: Vec<f64>,
}

impl Canvas {
    /// A `width` × `height` canvas filled with `background` and infinite depth.
    pub fn new(width: usize, height: usize, background: Rgb) -> Canvas {
        Canvas {
            width,
            height,
            colour: vec![background; width * height],
            depth: vec![f64::INFINITY; width * height],
        }
    }

    /// Fills a triangle with per-vertex colours (Gouraud), keeping the nearest surface per pixel.
    ///
    /// * `p`  the three corners as projected by [`Camera::project`] (pixels and depth)
    /// * `c`  the colour at each corner, interpolated linearly across the triangle
    ///
    /// A pixel is covered when its centre lies inside (either winding); degenerate triangles
    /// draw nothing.
    pub fn fill_triangle(&mut self, p: [[f64; 3]; 3], c: [Rgb; 3]) {
        let area = edge(p[0], p[1], p[2]);
        if area.abs() < 1e-12 || !area.is_finite() {
            return;
        }
        let (x0, x1) = pixel_range(
            p.iter().map(|q| q[0]).fold(f64::INFINITY, f64::min),
            p.iter().map(|q| q[0]).fold(f64::NEG_INFINITY, f64::max),
            self.width,
        );
        let (y0, y1) = pixel_range(
            p.iter().map(|q| q[1]).fold(f64::INFINITY, f64::min),
            p.iter().map(|q| q[1]).fold(f64::NEG_INFINITY, f64::max),
            self.height,
        );
        for y in y0..y1 {
            for x in x0..x1 {
                let s = [x as f64 + 0.5, y as f64 + 0.5, 0.0];
                let w = [
                    edge(p[1], p[2], s) / area,
                    edge(p[2], p[0], s) / area,
                    edge(p[0], p[1], s) / area,
                ];
                if w.iter().any(|&b| b < 0.0) {
                    continue;
                }
                let z = w[0] * p[0][2] + w[1] * p[1][2] + w[2] * p[2][2];
                let i = y * self.width + x;
                if z < self.depth[i] {
                    self.depth[i] = z;
                    let (a, b, d) = (w[0] as f32, w[1] as f32, w[2] as f32);
                    self.colour[i] = [0, 1, 2].map(|k| a * c[0][k] + b * c[1][k] + d * c[2][k]);
                }
            }
        }
    }

    /// Draws a line of `width` pixels from `a` to `b` (projected), blending `colour` at `alpha`.
    ///
    /// * `depth_bias`  `Some(b)`: only where the line is at most `b` behind the surface already
    ///   drawn (visible parts); `None`: everywhere (an x-ray view of hidden parts)
    ///
    /// Lines do not write depth, so they never hide each other or later surfaces.
    pub fn draw_line(
        &mut self,
        a: [f64; 3],
        b: [f64; 3],
        width: f64,
        colour: Rgb,
        alpha: f32,
        depth_bias: Option<f64>,
    ) {
        let r = 0.5 * width.max(1.0);
        let (x0, x1) = pixel_range(a[0].min(b[0]) - r, a[0].max(b[0]) + r, self.width);
        let (y0, y1) = pixel_range(a[1].min(b[1]) - r, a[1].max(b[1]) + r, self.height);
        let d = [b[0] - a[0], b[1] - a[1]];
        let len2 = d[0] * d[0] + d[1] * d[1];
        for y in y0..y1 {
            for x in x0..x1 {
                let s = [x as f64 + 0.5 - a[0], y as f64 + 0.5 - a[1]];
                let t = if len2 > 0.0 {
                    ((s[0] * d[0] + s[1] * d[1]) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let e = [s[0] - t * d[0], s[1] - t * d[1]];
                if e[0] * e[0] + e[1] * e[1] > r * r {
                    continue;
                }
                let i = y * self.width + x;
                let z = a[2] + t * (b[2] - a[2]);
                if depth_bias.is_some_and(|bias| z > self.depth[i] + bias) {
                    continue;
                }
                self.blend(i, colour, alpha);
            }
        }
    }

    /// Draws a filled disc of `radius` pixels with a dark ring around it at projected `p`,
    /// hidden where a surface lies more than `depth_bias` in front of it.
    pub fn draw_dot(&mut self, p: [f64; 3], radius: f64, colour: Rgb, depth_bias: f64) {
        let i0 = p[1].floor() as isize * self.width as isize + p[0].floor() as isize;
        let inside = p[0] >= 0.0
            && p[1] >= 0.0
            && (p[0] as usize) < self.width
            && (p[1] as usize) < self.height;
        // One depth test at the centre: a dot is either seen or not, never cut in half.
        if !inside || p[2] > self.depth[i0 as usize] + depth_bias {
            return;
        }
        let ring = radius * 1.35;
        let (x0, x1) = pixel_range(p[0] - ring, p[0] + ring, self.width);
        let (y0, y1) = pixel_range(p[1] - ring, p[1] + ring, self.height);
        for y in y0..y1 {
            for x in x0..x1 {
                let (dx, dy) = (x as f64 + 0.5 - p[0], y as f64 + 0.5 - p[1]);
                let d2 = dx * dx + dy * dy;
                let i = y * self.width + x;
                if d2 <= radius * radius {
                    self.colour[i] = colour;
                } else if d2 <= ring * ring {
                    self.colour[i] = [0.08, 0.08, 0.08];
                }
            }
        }
    }

    fn blend(&mut self, i: usize, colour: Rgb, alpha: f32) {
        let c = &mut self.colour[i];
        for k in 0..3 {
            c[k] = (1.0 - alpha) * c[k] + alpha * colour[k];
        }
    }

    /// The canvas box-filtered down by `factor` in each direction (its anti-aliasing), as 8-bit
    /// sRGB-ish values (the colours are used as display values directly).
    pub fn downsample(&self, factor: usize) -> Image {
        let f = factor.max(1);
        let (w, h) = (self.width / f, self.height / f);
        let mut out = Image::new(w, h, [255, 255, 255]);
        let norm = 1.0 / (f * f) as f32;
        for y in 0..h {
            for x in 0..w {
                let mut acc = [0.0f32; 3];
                for sy in 0..f {
                    for sx in 0..f {
                        let c = self.colour[(y * f + sy) * self.width + x * f + sx];
                        for k in 0..3 {
                            acc[k] += c[k];
                        }
                    }
                }
                out.pixels[y * w + x] = acc.map(|a| to_u8(a * norm));
            }
        }
        out
    }
}

/// A final 8-bit RGB image (row-major from the top), where text and colour bars are drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub pixels: Vec<[u8; 3]>,
}

impl Image {
    /// A `width` × `height` image filled with `background`.
    pub fn new(width: usize, height: usize, background: [u8; 3]) -> Image {
        Image {
            width,
            height,
            pixels: vec![background; width * height],
        }
    }

    /// The pixel at column `x`, row `y` (panics outside the image).
    pub fn pixel(&self, x: usize, y: usize) -> [u8; 3] {
        self.pixels[y * self.width + x]
    }

    /// Sets one pixel; outside the image nothing happens.
    pub fn put(&mut self, x: i64, y: i64, c: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height {
            self.pixels[y as usize * self.width + x as usize] = c;
        }
    }

    /// Fills the rectangle [x, x + w) × [y, y + h), clipped to the image.
    pub fn fill_rect(&mut self, x: i64, y: i64, w: i64, h: i64, c: [u8; 3]) {
        for yy in y..y + h {
            for xx in x..x + w {
                self.put(xx, yy, c);
            }
        }
    }

    /// Copies `src` with its top-left corner at (x, y), clipped.
    pub fn blit(&mut self, src: &Image, x: i64, y: i64) {
        for sy in 0..src.height {
            for sx in 0..src.width {
                self.put(x + sx as i64, y + sy as i64, src.pixel(sx, sy));
            }
        }
    }

    /// Draws ASCII `text` with the 8×8 bitmap font, each font pixel `size` pixels wide, top-left
    /// at (x, y). Characters outside ASCII are drawn as '?'.
    pub fn draw_text(&mut self, x: i64, y: i64, text: &str, size: i64, c: [u8; 3]) {
        for (n, ch) in text.chars().enumerate() {
            let code = if ch.is_ascii() {
                ch as usize
            } else {
                b'?' as usize
            };
            let glyph = font8x8::legacy::BASIC_LEGACY[code];
            let gx = x + n as i64 * 8 * size;
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..8 {
                    if bits & (1 << col) != 0 {
                        self.fill_rect(gx + col * size, y + row as i64 * size, size, size, c);
                    }
                }
            }
        }
    }

    /// Width in pixels of `text` drawn by [`Image::draw_text`] at `size`.
    pub fn text_width(text: &str, size: i64) -> i64 {
        text.chars().count() as i64 * 8 * size
    }

    /// The image as PNG bytes (8-bit RGB).
    pub fn encode_png(&self) -> Result<Vec<u8>> {
        let mut out = Vec::new();
        let fail = |e: png::EncodingError| Error::Invalid(format!("PNG encoding failed: {e}"));
        {
            let mut enc = png::Encoder::new(&mut out, self.width as u32, self.height as u32);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            let mut w = enc.write_header().map_err(fail)?;
            let data: Vec<u8> = self.pixels.iter().flatten().copied().collect();
            w.write_image_data(&data).map_err(fail)?;
            w.finish().map_err(fail)?;
        }
        Ok(out)
    }
}

/// Per-vertex colours shaded by a Lambert light (two-sided, with ambient), for Gouraud filling.
///
/// * `vertices`  #V by 3 positions
/// * `faces`     #F by 3 triangles
/// * `base`      #V colours before shading
/// * `camera`    gives the light direction (from the upper left of the eye)
///
/// Returns #V shaded colours. Normals are area-weighted face normals summed per vertex.
pub fn shade_vertices(
    vertices: &[Point],
    faces: &[[usize; 3]],
    base: &[Rgb],
    camera: &Camera,
) -> Vec<Rgb> {
    let mut normals = vec![[0.0f64; 3]; vertices.len()];
    for t in faces {
        let n = cross(
            sub(vertices[t[1]], vertices[t[0]]),
            sub(vertices[t[2]], vertices[t[0]]),
        );
        for &i in t {
            normals[i] = add(normals[i], n);
        }
    }
    let light = camera.light();
    let eye = camera.eye_direction();
    normals
        .iter()
        .zip(base)
        .map(|(n, c)| {
            let len = dot(*n, *n).sqrt();
            let (diffuse, rim) = if len > 0.0 {
                let n = scale(*n, 1.0 / len);
                (dot(n, light).abs(), 1.0 - dot(n, eye).abs())
            } else {
                (0.5, 0.0)
            };
            let k = (0.38 + 0.62 * diffuse - 0.12 * rim * rim) as f32;
            // Light added in proportion to how dark the colour is: on a dark error colour
            // (viridis' low end) the product alone leaves the shape unreadable.
            let luma = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
            let lift = (0.35 * diffuse.powi(3)) as f32 * (1.0 - luma).max(0.0);
            c.map(|x| (x * k + lift).clamp(0.0, 1.0))
        })
        .collect()
}

/// Draws a shaded mesh into `canvas` (seen by `camera`, which must match the canvas size).
///
/// * `vertices`  #V by 3, `faces` #F by 3 (indices checked: faces with an index beyond #V are
///   skipped), `colours` #V base colours
pub fn draw_mesh(
    canvas: &mut Canvas,
    camera: &Camera,
    vertices: &[Point],
    faces: &[[usize; 3]],
    colours: &[Rgb],
) {
    let shaded = shade_vertices(vertices, faces, colours, camera);
    let projected: Vec<[f64; 3]> = vertices.iter().map(|&p| camera.project(p)).collect();
    for t in faces {
        if t.iter().any(|&i| i >= vertices.len()) {
            continue;
        }
        canvas.fill_triangle(
            t.map(|i| projected[i]),
            [shaded[t[0]], shaded[t[1]], shaded[t[2]]],
        );
    }
}

/// The distinct undirected edges of `faces`, sorted (each once).
pub fn unique_edges(faces: &[[usize; 3]]) -> Vec<[usize; 2]> {
    let mut e: Vec<[usize; 2]> = faces
        .iter()
        .flat_map(|t| [[t[0], t[1]], [t[1], t[2]], [t[2], t[0]]])
        .map(|[a, b]| [a.min(b), a.max(b)])
        .collect();
    e.sort_unstable();
    e.dedup();
    e
}

/// Draws a cage as a wireframe over what the canvas holds: hidden edges faint (x-ray), visible
/// edges strong, so the cage reads as a 3D object around the mesh.
///
/// * `vertices`  #C by 3 cage positions, `faces` #G by 3
/// * `width`     line width in canvas pixels
pub fn draw_wireframe(
    canvas: &mut Canvas,
    camera: &Camera,
    vertices: &[Point],
    faces: &[[usize; 3]],
    width: f64,
    colour: Rgb,
) {
    let style = LineStyle {
        width,
        colour,
        hidden_alpha: 0.18,
        visible_alpha: 0.9,
    };
    draw_wireframe_styled(canvas, camera, vertices, faces, &style);
}

/// How [`draw_wireframe_styled`] draws a cage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStyle {
    /// Width of the visible edges in canvas pixels (hidden ones are 0.7 times as wide).
    pub width: f64,
    pub colour: Rgb,
    /// Opacity of the parts behind a surface (0: not drawn) and of the visible parts.
    pub hidden_alpha: f32,
    pub visible_alpha: f32,
}

/// [`draw_wireframe`] with the widths and opacities of `style`.
pub fn draw_wireframe_styled(
    canvas: &mut Canvas,
    camera: &Camera,
    vertices: &[Point],
    faces: &[[usize; 3]],
    style: &LineStyle,
) {
    let projected: Vec<[f64; 3]> = vertices.iter().map(|&p| camera.project(p)).collect();
    let edges: Vec<[usize; 2]> = unique_edges(faces)
        .into_iter()
        .filter(|e| e[1] < vertices.len())
        .collect();
    // A visible edge may sit slightly behind the surface it lies on: allow 0.3 % of the depth
    // range, in camera units.
    let bias = 0.003 * (canvas.width.max(canvas.height) as f64) / camera.pixels_per_unit();
    let (w, c) = (style.width, style.colour);
    if style.hidden_alpha > 0.0 {
        for e in &edges {
            let (a, b) = (projected[e[0]], projected[e[1]]);
            canvas.draw_line(a, b, w * 0.7, c, style.hidden_alpha, None);
        }
    }
    for e in &edges {
        let (a, b) = (projected[e[0]], projected[e[1]]);
        canvas.draw_line(a, b, w, c, style.visible_alpha, Some(bias));
    }
}

fn pixel_range(lo: f64, hi: f64, n: usize) -> (usize, usize) {
    let a = (lo - 0.5).ceil().max(0.0);
    let b = ((hi - 0.5).floor() + 1.0).min(n as f64);
    if a.is_nan() || b.is_nan() || a >= b {
        return (0, 0);
    }
    (a as usize, b as usize)
}

/// Twice the signed area of (a, b, c) in the image plane.
fn edge(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn to_u8(x: f32) -> u8 {
    (x.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

fn normalise(a: Point) -> Point {
    let n = dot(a, a).sqrt();
    if n > 0.0 {
        scale(a, 1.0 / n)
    } else {
        a
    }
}
