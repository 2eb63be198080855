// The triangles of beams and plane quads for neatfx's live WebGL 2 preview (web/preview.js), built
// from the element records the page reads back, as render/geometry.cpp builds them for neatfx
// render: ribbons along each beam's curve (fx::curve_point through its control points, colour and
// alpha blended along the same curve, soft tips, facing the eye), quads with projective weights
// (render::plane_quad), alpha-blended quads back to front. Each function names its C++ original.
'use strict';
window.neatfxMesh = (function () {
  const FLOATS = 10;  // floats a vertex: render::MeshVertex's position, colour + alpha, uv, q

  // Small vector helpers over [x, y, z] arrays.
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const lerp = (a, b, t) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
  const clamp = (x, lo, hi) => Math.min(Math.max(x, lo), hi);

  // fx::bezier_point (src/fx/class_beam.cpp): de Casteljau.
  function bezier_point(control, t) {
    if (control.length === 0) return [0, 0, 0];
    const p = control.map((c) => c.slice());
    for (let level = p.length - 1; level > 0; --level)
      for (let i = 0; i < level; ++i) p[i] = lerp(p[i], p[i + 1], t);
    return p[0];
  }

  // fx::curve_point: the Bezier curve, a uniform Catmull-Rom spline (ends repeated) or straight
  // segments through `points`.
  function curve_point(curve, points, t) {
    const n = points.length;
    if (curve === 'bezier' || n < 2) return bezier_point(points, t);
    const x = clamp(t, 0, 1) * (n - 1);
    const i = Math.min(Math.floor(x), n - 2), u = x - i;
    const p1 = points[i], p2 = points[i + 1];
    if (curve === 'polyline') return lerp(p1, p2, u);
    const p0 = i > 0 ? points[i - 1] : p1, p3 = i + 2 < n ? points[i + 2] : p2;
    const u2 = u * u, u3 = u2 * u;
    const w = [-0.5 * u3 + u2 - 0.5 * u, 1.5 * u3 - 2.5 * u2 + 1, -1.5 * u3 + 2 * u2 + 0.5 * u, 0.5 * u3 - 0.5 * u2];
    return [0, 1, 2].map((c) => p0[c] * w[0] + p1[c] * w[1] + p2[c] * w[2] + p3[c] * w[3]);
  }

  // render::append_ribbon with cross_section (the glow gives a soft line): triangles facing `eye`
  // around the tangent, the side flipped where it would twist between points.
  function append_ribbon(out, points, eye) {
    const n = points.length;
    if (n < 2) return;
    let last_side = [0, 0, 0];
    const edges = [];
    for (let i = 0; i < n; ++i) {
      const tangent = sub(points[i + 1 < n ? i + 1 : n - 1].position, points[i === 0 ? 0 : i - 1].position);
      let side = cross(tangent, sub(eye, points[i].position));
      const len = Math.sqrt(dot(side, side));
      if (len > 1e-12 && Number.isFinite(len)) {
        side = side.map((c) => c / len);
        if (dot(side, last_side) < 0) side = side.map((c) => -c);
        last_side = side;
      } else {
        side = last_side;  // tangent along the view ray (or a repeated point)
      }
      const p = points[i].position, h = 0.5 * points[i].width, c = points[i].colour;
      edges.push([[p[0] - side[0] * h, p[1] - side[1] * h, p[2] - side[2] * h, ...c, 0.5, 0, 1],
                  [p[0] + side[0] * h, p[1] + side[1] * h, p[2] + side[2] * h, ...c, 0.5, 1, 1]]);
    }
    for (let i = 0; i + 1 < n; ++i)
      out.push(edges[i][0], edges[i][1], edges[i + 1][1], edges[i][0], edges[i + 1][1], edges[i + 1][0]);
  }

  // render::plane_quad: corners with uv (0,0) (1,0) (1,1) (0,1) and, for a convex quad, the
  // projective weights q (Heckbert's quad mapping) that keep the texture from creasing.
  function plane_quad(p, c) {
    const uv = [[0, 0], [1, 0], [1, 1], [0, 1]], q = [1, 1, 1, 1];
    const e = sub(p[2], p[0]), f = sub(p[3], p[1]), g = sub(p[1], p[0]);
    const nrm = cross(e, f), nn = dot(nrm, nrm);
    if (nn > 1e-12 * dot(e, e) * dot(f, f)) {
      const s = dot(cross(g, f), nrm) / nn, t = dot(cross(g, e), nrm) / nn, edge = 1e-3;
      if (s > edge && s < 1 - edge && t > edge && t < 1 - edge) {
        q[0] = 1 / (1 - s);
        q[2] = 1 / s;
        q[1] = 1 / (1 - t);
        q[3] = 1 / t;
      }
    }
    return [0, 1, 2, 3].map((k) => [...p[k], ...c[k], ...uv[k], q[k]]);
  }

  // The live owners' triangles (render::build_beams, render::build_planes) as FLOATS floats a
  // vertex: `records` holds `capacity` owners of d.elements records, `stride` floats each
  // (position + size, colour + alpha, velocity + age, then time to live, random constant, alive).
  function build(records, stride, d, capacity) {
    const E = d.elements, out = [];
    const at = (e, f) => records.subarray(e * stride + f, e * stride + f + 4);
    const alive = (o) => records[o * E * stride + 14] > 0.5;
    if (d.geometry === 'curves') {
      const b = d.beam;
      for (let o = 0; o < capacity; ++o) {
        if (!alive(o)) continue;
        // fx::System::beam_sample: position, colour and (size, alpha) along the same curve.
        const pos = [], rgb = [], size_alpha = [];
        for (let k = 0; k < E; ++k) {
          const p = at(o * E + k, 0), c = at(o * E + k, 4);
          pos.push([p[0], p[1], p[2]]);
          rgb.push([c[0], c[1], c[2]]);
          size_alpha.push([p[3], c[3], 0]);
        }
        const points = [];
        for (let s = 0; s <= b.segments; ++s) {
          const t = s / b.segments;
          const c = curve_point(b.curve, rgb, t), sa = curve_point(b.curve, size_alpha, t);
          const end = Math.min(t, 1 - t) / b.tip;  // soft tips
          const fade = end >= 1 ? 1 : end * end * (3 - 2 * end);
          points.push({ position: curve_point(b.curve, pos, t), width: b.width,
                        colour: [clamp(c[0], 0, 1), clamp(c[1], 0, 1), clamp(c[2], 0, 1), clamp(sa[1], 0, 1) * fade] });
        }
        append_ribbon(out, points, d.eye);
      }
    } else {
      const quads = [];
      for (let o = 0; o < capacity; ++o) {
        if (!alive(o)) continue;
        const p = [], c = [], centre = [0, 0, 0];
        for (let k = 0; k < 4; ++k) {
          const x = at(o * 4 + k, 0), y = at(o * 4 + k, 4);
          p.push([x[0], x[1], x[2]]);
          c.push([y[0], y[1], y[2], y[3]]);
          for (let j = 0; j < 3; ++j) centre[j] += 0.25 * x[j];
        }
        const v = sub(centre, d.eye);
        quads.push({ v: plane_quad(p, c), depth: dot(v, v) });
      }
      if (d.blend === 'alpha') quads.sort((a, b) => b.depth - a.depth);  // back to front (stable)
      for (const q of quads) out.push(q.v[0], q.v[1], q.v[2], q.v[0], q.v[2], q.v[3]);
    }
    const data = new Float32Array(out.length * FLOATS);
    out.forEach((v, k) => data.set(v, k * FLOATS));
    return data;
  }

  return { FLOATS, build };
})();
