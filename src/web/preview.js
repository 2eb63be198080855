// neatfx's live effect preview in WebGL 2 (docs/architecture.md, "Web pages"). The page holds the
// data web/preview.cpp makes (JSON in the script element a canvas's data-preview names): the
// generated GLSL ES step shader, the renderer's billboard, mesh and tone shaders, the emission
// settings and neatfx render's camera. WebGL 2 has no compute shaders, so each 1/60 s step is a
// transform feedback pass: the step shader reads every element record from one buffer and writes
// the next record into the other, then the two swap. Particles are drawn from the records as
// instanced billboards; the triangles of beams and plane quads are built from the records read
// back, as render/geometry.cpp builds them (web/mesh.js, loaded before this file), and drawn with
// the renderer's mesh shader; additive light is tone-mapped from a float buffer as neatfx's
// renderer does; a trail effect's points are copies of the records in a ring of rows,
// dropped on fx::System's clock. `?t=SECONDS` in the page's address shows the still frame at that
// time instead (round(t * 60) steps, as neatfx render). Each canvas reports its state in
// data-state: "loading", "running", "still" or "error".
'use strict';
(function () {
  const RECORD_BYTES = 64;  // four vec4 (shader/generate.h, glsl:: and webgl::)
  const RECORD_FLOATS = RECORD_BYTES / 4;  // position + size, colour + alpha, velocity + age, life

  // fx::EmissionClock::due (src/fx/system.cpp), step for step: bursts, then the rate with its
  // fraction carried to the next step.
  class EmissionClock {
    constructor(e, step) {
      this.e = e;
      this.step = step;
      this.accumulator = 0;
      this.next_burst = 0;
    }
    due(time) {
      let want = 0;
      if (this.e.burst_count > 0 && time >= this.next_burst - 1e-9) {
        want += this.e.burst_count;
        this.next_burst = this.e.burst_interval > 0 ? this.next_burst + this.e.burst_interval : Infinity;
      }
      this.accumulator += this.e.rate * this.step;
      const whole = Math.floor(this.accumulator + 1e-9);
      this.accumulator = Math.max(0, this.accumulator - whole);
      return want + whole;
    }
  }

  function fail(canvas, message) {
    canvas.dataset.state = 'error';
    console.error('neatfx preview: ' + message);
    const note = document.createElement('p');
    note.className = 'preview-error';
    note.textContent = 'The live preview could not run: ' + message;
    canvas.insertAdjacentElement('afterend', note);
  }

  function compile(gl, type, source, what) {
    const s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(what + ': ' + gl.getShaderInfoLog(s));
    return s;
  }

  function program(gl, vertex, fragment, what, setup) {
    const p = gl.createProgram();
    gl.attachShader(p, compile(gl, gl.VERTEX_SHADER, vertex, what + ' vertex shader'));
    gl.attachShader(p, compile(gl, gl.FRAGMENT_SHADER, fragment, what + ' fragment shader'));
    if (setup) setup(p);
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(what + ' link: ' + gl.getProgramInfoLog(p));
    return p;
  }

  const STEP_FRAGMENT = '#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { o = vec4(0.0); }\n';

  class Preview {
    constructor(canvas, data, glow) {
      this.canvas = canvas;
      this.d = data;
      const gl = canvas.getContext('webgl2', { alpha: false, antialias: false, premultipliedAlpha: true,
                                              preserveDrawingBuffer: true });
      if (!gl) throw new Error('this browser has no WebGL 2');
      this.gl = gl;
      const sh = data.shaders;
      this.step_program = program(gl, sh.step, STEP_FRAGMENT, 'particle step', (p) => {
        data.step.attributes.forEach((a, k) => gl.bindAttribLocation(p, k, a.name));
        gl.transformFeedbackVaryings(p, data.outputs, gl.INTERLEAVED_ATTRIBS);
      });
      this.billboard = program(gl, sh.billboard_vertex, sh.particle_fragment, 'billboard');
      this.tone = program(gl, sh.tone_vertex, sh.tone_fragment, 'tone map');
      this.capacity = data.capacity;  // owners: particles, beams or quads
      this.records = data.capacity * data.elements;
      // The two record buffers, a step VAO reading each and a draw VAO instancing from each.
      this.buffers = [0, 1].map(() => gl.createBuffer());
      const corners = gl.createBuffer();  // the renderer's quad: two triangles of -0.5..0.5 corners
      gl.bindBuffer(gl.ARRAY_BUFFER, corners);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, -0.5, 0.5, 0.5, -0.5, 0.5]),
                    gl.STATIC_DRAW);
      this.step_vaos = this.buffers.map((b) => {
        const vao = gl.createVertexArray();
        gl.bindVertexArray(vao);
        gl.bindBuffer(gl.ARRAY_BUFFER, b);
        data.step.attributes.forEach((a, k) => {
          gl.enableVertexAttribArray(k);
          gl.vertexAttribPointer(k, 4, gl.FLOAT, false, RECORD_BYTES, a.offset);
        });
        return vao;
      });
      // Plane corners read their quad's corners from the records before the step, copied into a
      // float texture (shader::webgl::kRecordTexture); the buffers fill whole rows of it.
      this.buffer_bytes = this.records * RECORD_BYTES;
      if (data.step.texture) {
        const w = data.step.texture_width, h = Math.ceil(this.records * 4 / w);
        this.records_texture = { texture: gl.createTexture(), width: w, height: h };
        gl.bindTexture(gl.TEXTURE_2D, this.records_texture.texture);
        gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, w, h);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        gl.bindTexture(gl.TEXTURE_2D, null);
        this.buffer_bytes = w * h * 16;
      }
      this.draw_vaos = this.buffers.map((b) => {
        const vao = gl.createVertexArray();
        gl.bindVertexArray(vao);
        gl.bindBuffer(gl.ARRAY_BUFFER, corners);
        gl.enableVertexAttribArray(0);
        gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 8, 0);
        gl.bindBuffer(gl.ARRAY_BUFFER, b);
        const instance = (loc, size, offset) => {
          gl.enableVertexAttribArray(loc);
          gl.vertexAttribPointer(loc, size, gl.FLOAT, false, RECORD_BYTES, offset);
          gl.vertexAttribDivisor(loc, 1);
        };
        instance(1, 3, 0);   // i_pos: position
        instance(2, 4, 16);  // i_colour: colour + alpha
        instance(3, 1, 12);  // i_size: size (0 for a free slot: nothing drawn)
        return vao;
      });
      if (data.trail) this.make_trail(corners);
      if (data.geometry !== 'particles') this.make_mesh();
      this.tone_vao = gl.createVertexArray();
      this.feedback = gl.createTransformFeedback();
      gl.bindVertexArray(null);
      gl.bindBuffer(gl.ARRAY_BUFFER, null);
      // The glow sprite, premultiplied and mipmapped like render::Texture.
      this.texture = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, this.texture);
      gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, true);
      gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, glow);
      gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
      gl.generateMipmap(gl.TEXTURE_2D);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      this.hdr = data.blend === 'additive' ? this.make_hdr() : null;
      this.reset();
    }

    // Trail points (fx::System's trail): a ring of `length` rows, each a copy of every record at a
    // drop, drawn row by row with the slot's record now beside it (a point shows only while its
    // particle lives: the same spawn time).
    make_trail(corners) {
      const gl = this.gl, t = this.d.trail;
      this.trail_program = program(gl, this.d.shaders.trail_vertex, this.d.shaders.particle_fragment, 'trail point');
      this.trail_buffer = gl.createBuffer();
      this.trail_vao = gl.createVertexArray();
      gl.bindVertexArray(this.trail_vao);
      gl.bindBuffer(gl.ARRAY_BUFFER, corners);
      gl.enableVertexAttribArray(0);
      gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 8, 0);
      for (let loc = 1; loc <= 4; ++loc) {
        gl.enableVertexAttribArray(loc);
        gl.vertexAttribDivisor(loc, 1);
      }
      gl.bindVertexArray(null);
      this.row_step = new Array(t.length).fill(0);
    }

    // Beams and plane quads: the records read back each frame, the triangles built from them into
    // a stream buffer in render::MeshVertex's layout, drawn with the renderer's mesh shader.
    make_mesh() {
      const gl = this.gl;
      this.mesh = program(gl, this.d.shaders.mesh_vertex, this.d.shaders.particle_fragment, 'mesh');
      this.mesh_buffer = gl.createBuffer();
      this.mesh_vao = gl.createVertexArray();
      gl.bindVertexArray(this.mesh_vao);
      gl.bindBuffer(gl.ARRAY_BUFFER, this.mesh_buffer);
      [[0, 3, 0], [1, 4, 3], [2, 2, 7], [3, 1, 9]].forEach(([loc, size, at]) => {  // a_pos a_colour a_uv a_q
        gl.enableVertexAttribArray(loc);
        gl.vertexAttribPointer(loc, size, gl.FLOAT, false, neatfxMesh.FLOATS * 4, at * 4);
      });
      gl.bindVertexArray(null);
      this.readback = new Float32Array(this.records * RECORD_FLOATS);
    }

    // The additive light's float buffer (RGBA16F, as the renderer's); without float render targets
    // the light is drawn straight, clipped instead of tone-mapped, and the page says so.
    make_hdr() {
      const gl = this.gl;
      if (!gl.getExtension('EXT_color_buffer_float')) {
        console.warn('neatfx preview: no float render targets here; additive light is clipped, not tone-mapped');
        return null;
      }
      const texture = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, this.canvas.width, this.canvas.height, 0, gl.RGBA, gl.HALF_FLOAT, null);
      for (const [k, v] of [[gl.TEXTURE_MIN_FILTER, gl.LINEAR], [gl.TEXTURE_MAG_FILTER, gl.LINEAR],
                            [gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE], [gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE]])
        gl.texParameteri(gl.TEXTURE_2D, k, v);
      const fbo = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
      const ok = gl.checkFramebufferStatus(gl.FRAMEBUFFER) === gl.FRAMEBUFFER_COMPLETE;
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      if (!ok) throw new Error('the float light buffer is incomplete');
      return { texture, fbo };
    }

    // Every slot free, time 0: the effect starts again.
    reset() {
      const gl = this.gl;
      const zeros = new Float32Array(this.buffer_bytes / 4);
      for (const b of this.buffers) {
        gl.bindBuffer(gl.ARRAY_BUFFER, b);
        gl.bufferData(gl.ARRAY_BUFFER, zeros, gl.DYNAMIC_COPY);
      }
      if (this.d.trail) {
        gl.bindBuffer(gl.ARRAY_BUFFER, this.trail_buffer);
        gl.bufferData(gl.ARRAY_BUFFER, this.capacity * RECORD_BYTES * this.d.trail.length, gl.DYNAMIC_COPY);
        this.row_step.fill(0);
        this.trail_clock = 0;
        this.trail_head = 0;
      }
      gl.bindBuffer(gl.ARRAY_BUFFER, null);
      this.current = 0;
      this.steps = 0;
      this.serial = 0;   // spawn number of the next particle
      this.ring = 0;     // its slot
      this.clock = new EmissionClock(this.d.emission, this.d.step_seconds);
      this.free_at = new Float64Array(this.capacity);  // per slot: when it is surely free again
    }

    // One internal step of 1/60 s.
    step() {
      const gl = this.gl, p = this.step_program;
      const time = this.steps * this.d.step_seconds;
      // Slots are taken in ring order, and each is free again by its spawn time plus the longest
      // life, so the free ones always follow the ring's position: this step's new particles go into
      // the run of free slots there, and what does not fit is dropped, not banked (fx::System caps
      // its particles so). A slot whose particle dies early waits for the longest life.
      // Beams do not emit: every one whose slot is free (it died) is reborn there.
      let due = 0;
      if (!this.d.emits) {
        due = this.capacity;
      } else {
        const want = this.clock.due(time), life = this.d.emission.ttl_max + this.d.step_seconds;
        while (due < want && due < this.capacity && this.free_at[(this.ring + due) % this.capacity] <= time) {
          this.free_at[(this.ring + due) % this.capacity] = time + life;
          ++due;
        }
      }
      // fx::System::step_fixed's drop clock: at most one drop a step, the slack absorbing drift.
      let drop = false;
      if (this.d.trail) {
        const interval = this.d.trail.interval;
        this.trail_clock += this.d.step_seconds;
        drop = this.trail_clock >= interval - 1e-6;
        if (drop) {
          this.trail_clock = Math.min(this.trail_clock - interval, interval);
          this.row_step[this.trail_head] = this.steps;
        }
      }
      gl.useProgram(p);
      const rt = this.records_texture;
      if (rt) {  // the records now, as the step's texture on unit 1
        gl.activeTexture(gl.TEXTURE1);
        gl.bindTexture(gl.TEXTURE_2D, rt.texture);
        gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, this.buffers[this.current]);
        gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, rt.width, rt.height, gl.RGBA, gl.FLOAT, 0);
        gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, null);
        gl.uniform1i(gl.getUniformLocation(p, this.d.step.texture), 1);
      }
      gl.uniform1ui(gl.getUniformLocation(p, 'u_capacity'), this.capacity);
      gl.uniform1ui(gl.getUniformLocation(p, 'u_emit_start'), this.ring);
      gl.uniform1ui(gl.getUniformLocation(p, 'u_emit'), due);
      gl.uniform1ui(gl.getUniformLocation(p, 'u_serial'), this.serial >>> 0);
      gl.uniform1f(gl.getUniformLocation(p, 'u_time'), time);
      const next = 1 - this.current;
      gl.bindVertexArray(this.step_vaos[this.current]);
      gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, this.feedback);
      gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, this.buffers[next]);
      gl.enable(gl.RASTERIZER_DISCARD);
      gl.beginTransformFeedback(gl.POINTS);
      gl.drawArrays(gl.POINTS, 0, this.records);
      gl.endTransformFeedback();
      gl.disable(gl.RASTERIZER_DISCARD);
      gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
      gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
      gl.bindVertexArray(null);
      if (rt) {
        gl.bindTexture(gl.TEXTURE_2D, null);
        gl.activeTexture(gl.TEXTURE0);
      }
      this.current = next;
      if (drop) {  // the records after this step's move into the head row
        const row_bytes = this.capacity * RECORD_BYTES;
        gl.bindBuffer(gl.COPY_READ_BUFFER, this.buffers[next]);
        gl.bindBuffer(gl.COPY_WRITE_BUFFER, this.trail_buffer);
        gl.copyBufferSubData(gl.COPY_READ_BUFFER, gl.COPY_WRITE_BUFFER, 0, this.trail_head * row_bytes, row_bytes);
        gl.bindBuffer(gl.COPY_READ_BUFFER, null);
        gl.bindBuffer(gl.COPY_WRITE_BUFFER, null);
        this.trail_head = (this.trail_head + 1) % this.d.trail.length;
      }
      if (this.d.emits) this.ring = (this.ring + due) % this.capacity;
      this.serial += due;
      this.steps += 1;
      if (this.d.restart_seconds > 0 && this.steps * this.d.step_seconds >= this.d.restart_seconds) this.reset();
    }

    // The live records as the renderer draws them (render/renderer.cpp): billboards, or beams' and
    // planes' triangles.
    draw() {
      const gl = this.gl, d = this.d, bg = d.background, w = this.canvas.width, h = this.canvas.height;
      gl.viewport(0, 0, w, h);
      gl.disable(gl.DEPTH_TEST);
      gl.disable(gl.CULL_FACE);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.clearColor(bg[0], bg[1], bg[2], 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      if (this.hdr) {
        gl.bindFramebuffer(gl.FRAMEBUFFER, this.hdr.fbo);
        gl.clearColor(0, 0, 0, 0);
        gl.clear(gl.COLOR_BUFFER_BIT);
      }
      gl.enable(gl.BLEND);
      gl.blendEquation(gl.FUNC_ADD);
      if (d.blend === 'additive') gl.blendFuncSeparate(gl.ONE, gl.ONE, gl.ONE, gl.ONE);
      else gl.blendFuncSeparate(gl.ONE, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, this.texture);
      if (this.d.trail) this.draw_trail();
      const b = this.mesh || this.billboard;
      gl.useProgram(b);
      gl.uniformMatrix4fv(gl.getUniformLocation(b, 'u_view'), false, d.view);
      gl.uniformMatrix4fv(gl.getUniformLocation(b, 'u_proj'), false, d.projection);
      gl.uniform1i(gl.getUniformLocation(b, 'u_texture'), 0);
      gl.uniform1i(gl.getUniformLocation(b, 'u_textured'), 1);
      gl.uniform1f(gl.getUniformLocation(b, 'u_intensity'), 1);
      if (this.mesh) {
        gl.bindBuffer(gl.COPY_READ_BUFFER, this.buffers[this.current]);  // the records now, read back
        gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, this.readback);
        gl.bindBuffer(gl.COPY_READ_BUFFER, null);
        const vertices = neatfxMesh.build(this.readback, RECORD_FLOATS, d, this.capacity);
        gl.bindVertexArray(this.mesh_vao);
        gl.bindBuffer(gl.ARRAY_BUFFER, this.mesh_buffer);
        gl.bufferData(gl.ARRAY_BUFFER, vertices, gl.STREAM_DRAW);
        gl.bindBuffer(gl.ARRAY_BUFFER, null);
        if (vertices.length > 0) gl.drawArrays(gl.TRIANGLES, 0, vertices.length / neatfxMesh.FLOATS);
      } else {
        gl.uniform3f(gl.getUniformLocation(b, 'u_origin'), 0, 0, 0);
        gl.bindVertexArray(this.draw_vaos[this.current]);
        gl.drawArraysInstanced(gl.TRIANGLES, 0, 6, this.capacity);
      }
      if (this.hdr) {  // tone-map the light onto the background
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        gl.useProgram(this.tone);
        gl.uniform1i(gl.getUniformLocation(this.tone, 'u_hdr'), 0);
        gl.uniform1f(gl.getUniformLocation(this.tone, 'u_knee'), d.tone_knee);
        gl.bindTexture(gl.TEXTURE_2D, this.hdr.texture);
        gl.blendFuncSeparate(gl.ONE, gl.ONE, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
        gl.bindVertexArray(this.tone_vao);
        gl.drawArrays(gl.TRIANGLES, 0, 3);
      }
      gl.bindVertexArray(null);
      gl.useProgram(null);
      const error = gl.getError();
      if (error !== gl.NO_ERROR) throw new Error('WebGL error 0x' + error.toString(16));
    }

    // The trail points, oldest row first, as fx::System::trail_point ages them: a row's points
    // shrink and fade over the trail's life and are gone after it.
    draw_trail() {
      const gl = this.gl, d = this.d, t = d.trail, p = this.trail_program, L = t.length;
      gl.useProgram(p);
      gl.uniformMatrix4fv(gl.getUniformLocation(p, 'u_view'), false, d.view);
      gl.uniformMatrix4fv(gl.getUniformLocation(p, 'u_proj'), false, d.projection);
      gl.uniform3f(gl.getUniformLocation(p, 'u_origin'), 0, 0, 0);
      gl.uniform1f(gl.getUniformLocation(p, 'u_trail_size'), t.size);
      gl.uniform1i(gl.getUniformLocation(p, 'u_texture'), 0);
      gl.uniform1i(gl.getUniformLocation(p, 'u_textured'), 1);
      gl.uniform1f(gl.getUniformLocation(p, 'u_intensity'), 1);
      gl.bindVertexArray(this.trail_vao);
      gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers[this.current]);
      gl.vertexAttribPointer(4, 4, gl.FLOAT, false, RECORD_BYTES, 48);  // c_life: the slot now
      gl.bindBuffer(gl.ARRAY_BUFFER, this.trail_buffer);
      for (let k = L - 1; k >= 0; --k) {
        const row = (this.trail_head + L - 1 - k) % L;
        const age = (this.steps - 1 - this.row_step[row]) * d.step_seconds;
        if (this.steps === 0 || age >= t.life || age < 0) continue;
        const base = row * this.capacity * RECORD_BYTES;
        gl.vertexAttribPointer(1, 4, gl.FLOAT, false, RECORD_BYTES, base);       // t_pos_size
        gl.vertexAttribPointer(2, 4, gl.FLOAT, false, RECORD_BYTES, base + 16);  // t_colour
        gl.vertexAttribPointer(3, 4, gl.FLOAT, false, RECORD_BYTES, base + 48);  // t_life
        gl.uniform1f(gl.getUniformLocation(p, 'u_left'), Math.max(0, 1 - age / t.life));
        gl.drawArraysInstanced(gl.TRIANGLES, 0, 6, this.capacity);
      }
      gl.bindBuffer(gl.ARRAY_BUFFER, null);
      gl.bindVertexArray(null);
    }

    // Runs in real time from now on: the internal steps that fit, at most max_steps_per_frame per
    // frame (a longer stall drops the excess, as fx::System::step does).
    run() {
      this.canvas.dataset.state = 'running';
      let last = null, owed = 0;
      const frame = (now) => {
        try {
          if (last !== null) owed += (now - last) / 1000 / this.d.step_seconds;
          last = now;
          const n = Math.min(Math.floor(owed), this.d.max_steps_per_frame);
          owed = Math.min(owed - n, 1);
          for (let k = 0; k < n; ++k) this.step();
          this.draw();
          this.canvas.dataset.steps = String(this.steps);
          requestAnimationFrame(frame);
        } catch (e) {
          fail(this.canvas, e.message);
        }
      };
      requestAnimationFrame(frame);
    }

    // The frame at `seconds`: round(seconds * 60) steps, a few hundred per animation frame.
    still(seconds) {
      const target = Math.round(seconds / this.d.step_seconds);
      const frame = () => {
        try {
          for (let k = 0; k < 300 && this.steps < target; ++k) this.step();
          if (this.steps < target) return requestAnimationFrame(frame);
          this.draw();
          this.canvas.dataset.steps = String(this.steps);
          this.canvas.dataset.state = 'still';
        } catch (e) {
          fail(this.canvas, e.message);
        }
      };
      requestAnimationFrame(frame);
    }
  }

  function start(canvas) {
    canvas.dataset.state = 'loading';
    let data;
    try {
      data = JSON.parse(document.getElementById(canvas.dataset.preview).textContent);
    } catch (e) {
      return fail(canvas, 'its data cannot be read: ' + e.message);
    }
    if (data.capped) {
      const note = document.createElement('p');
      note.className = 'preview-note';
      note.textContent = 'The preview simulates at most ' + data.capacity + ' ' + data.owners + '.';
      canvas.insertAdjacentElement('afterend', note);
    }
    const glow = new Image();
    glow.onerror = () => fail(canvas, 'the glow sprite ' + canvas.dataset.glow + ' did not load');
    glow.onload = () => {
      try {
        const preview = new Preview(canvas, data, glow);
        const t = new URLSearchParams(window.location.search).get('t');
        if (t !== null && Number.isFinite(Number(t)) && Number(t) >= 0 && Number(t) <= 600) preview.still(Number(t));
        else preview.run();
      } catch (e) {
        fail(canvas, e.message);
      }
    };
    glow.src = canvas.dataset.glow;
  }

  for (const canvas of document.querySelectorAll('canvas[data-preview]')) start(canvas);
})();
