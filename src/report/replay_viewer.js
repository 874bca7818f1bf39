// The 3D replay of a run in report.html, drawn with three.js (Debian's libjs-three, r111, inlined into
// the page before this script). The data (pictures/browser_replay.h) is in the page's
// <script type="application/json" id="ridersim-replay-data">: the shapes the OSMesa renderer draws, a
// pose of each per frame (millimetres, quaternions times 10^4), the ground, and the time line (curves
// and events). Nothing is fetched.
//
// window.ridersimReplay is the page's handle for people and tests: seek(t) shows the frame nearest to
// t [s] and draws it at once; pixelStats() reads the canvas back.
(function () {
  'use strict';
  const root = document.getElementById('replay');
  const data = JSON.parse(document.getElementById('ridersim-replay-data').textContent);
  const scene = data.scene, timeline = data.timeline;
  const times = scene.times, frameCount = times.length, shapeCount = scene.shapes.length;
  const duration = times[frameCount - 1];
  const span = duration > 0 ? duration : 1;  // the time axis of a run that ended at its start
  const api = { frameCount: frameCount, duration: duration, error: null };
  window.ridersimReplay = api;

  function fail(message) {
    api.error = message;
    const note = document.createElement('p');
    note.className = 'replay-error';
    note.textContent = 'The 3D replay cannot be shown: ' + message;
    root.querySelector('.replay-view').appendChild(note);
  }
  if (typeof THREE === 'undefined') { fail('three.js is missing from the page'); return; }

  const rgb = (c) => new THREE.Color(c[0], c[1], c[2]);
  const style = scene.style;

  // --- the 3D view --------------------------------------------------------------------------------
  const canvas = root.querySelector('canvas.replay-canvas');
  let renderer;
  try {
    // preserveDrawingBuffer: the picture stays readable (pixelStats, screenshots) after it is shown.
    renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    fail('this browser gives no WebGL (' + e.message + ')');
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const world = new THREE.Scene();
  world.background = rgb(style.background);
  const camera = new THREE.PerspectiveCamera(35, 16 / 9, 0.05, 200);
  world.add(new THREE.AmbientLight(0xffffff, 0.45));
  const light = style.light_direction;
  const key = new THREE.DirectionalLight(0xffffff, 0.6);
  key.position.set(light[0], light[1], light[2]);
  const fill = new THREE.DirectionalLight(0xffffff, 0.25);
  fill.position.set(-light[0], light[1], -light[2]);
  world.add(key, fill);

  function lineSegments(flatMm, color) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(flatMm.map((v) => v / 1000), 3));
    return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: rgb(color) }));
  }

  // The ground as the renderer draws it: flat, its plane and grid; otherwise its sampled surface
  // (triangles coloured by zone and slope), grid lines and the outlines of sharp edges.
  function addGround(ground) {
    const size = 2 * ground.reach_m, cx = ground.centre_m[0], cz = ground.centre_m[1];
    if (ground.flat) {
      const plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(size, size),
                                   new THREE.MeshBasicMaterial({ color: rgb(style.ground) }));
      plane.rotation.x = -Math.PI / 2;
      plane.position.set(cx, ground.height_m, cz);
      world.add(plane);
      const spacing = style.grid_spacing_m, cells = Math.round(size / spacing);
      const minor = new THREE.GridHelper(cells * spacing, cells, rgb(style.grid), rgb(style.grid));
      const majorCells = Math.round(cells / style.major_grid_every);
      const major = new THREE.GridHelper(majorCells * spacing * style.major_grid_every, majorCells,
                                         rgb(style.major_grid), rgb(style.major_grid));
      minor.position.set(cx, ground.height_m + 0.001, cz);
      major.position.set(cx, ground.height_m + 0.002, cz);
      world.add(minor, major);
      return;
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(ground.positions_mm.map((v) => v / 1000), 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute(ground.colors_255.map((v) => v / 255), 3));
    // r111 takes THREE.VertexColors; later releases a boolean.
    const vertexColors = THREE.VertexColors !== undefined ? THREE.VertexColors : true;
    world.add(new THREE.Mesh(g, new THREE.MeshBasicMaterial({ vertexColors: vertexColors, side: THREE.DoubleSide })));
    world.add(lineSegments(ground.minor_lines_mm, style.grid), lineSegments(ground.major_lines_mm, style.major_grid),
              lineSegments(ground.edge_lines_mm, style.edge));
  }
  addGround(scene.ground);

  // One object per shape, posed each frame. A line (the handlebar) is drawn as a thin rod.
  const kRodRadiusPerPixel = 0.0025;  // [m per line-width pixel]: a 4 px line is a 1 cm rod
  function shapeObject(s) {
    const material = new THREE.MeshLambertMaterial({ color: rgb(s.color), transparent: s.opacity < 1, opacity: s.opacity });
    const object = new THREE.Group();
    let mesh;
    if (s.kind === 'box') {
      mesh = new THREE.Mesh(new THREE.BoxBufferGeometry(2 * s.size[0], 2 * s.size[1], 2 * s.size[2]), material);
    } else if (s.kind === 'cylinder') {  // along y, as Simbody's
      mesh = new THREE.Mesh(new THREE.CylinderBufferGeometry(s.size[0], s.size[0], 2 * s.size[1], 40), material);
      mesh.scale.set(1, 1, s.size[2] / s.size[0]);
    } else if (s.kind === 'ellipsoid') {
      mesh = new THREE.Mesh(new THREE.SphereBufferGeometry(1, 32, 20), material);
      mesh.scale.set(s.size[0], s.size[1], s.size[2]);
    } else if (s.kind === 'line') {
      const a = new THREE.Vector3().fromArray(s.from), b = new THREE.Vector3().fromArray(s.to);
      const length = a.distanceTo(b), r = kRodRadiusPerPixel * s.width_px;
      mesh = new THREE.Mesh(new THREE.CylinderBufferGeometry(r, r, length, 12), material);
      mesh.position.copy(a).add(b).multiplyScalar(0.5);
      mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
    } else {
      return object;
    }
    object.add(mesh);
    return object;
  }
  const objects = scene.shapes.map(shapeObject);
  objects.forEach((o) => world.add(o));

  // The camera looks at the mean position of the shapes, from the three-quarter side, and follows it;
  // a drag turns the view around that point (OrbitControls, if the page has it).
  const centre = new THREE.Vector3();
  function poseFrame(k) {
    const p = scene.poses, base = 7 * shapeCount * k;
    centre.set(0, 0, 0);
    for (let i = 0; i < shapeCount; ++i) {
      const j = base + 7 * i;
      objects[i].position.set(p[j] / 1000, p[j + 1] / 1000, p[j + 2] / 1000);
      objects[i].quaternion.set(p[j + 3] / 1e4, p[j + 4] / 1e4, p[j + 5] / 1e4, p[j + 6] / 1e4).normalize();
      centre.add(objects[i].position);
    }
    if (shapeCount) centre.multiplyScalar(1 / shapeCount);
  }
  poseFrame(0);
  const offset = new THREE.Vector3(2.6, 1.3, 3.4);
  camera.position.copy(centre).add(offset);
  camera.lookAt(centre);
  const controls = THREE.OrbitControls ? new THREE.OrbitControls(camera, canvas) : null;
  if (controls) { controls.target.copy(centre); controls.update(); }
  const lastCentre = centre.clone();

  function resize() {
    const width = canvas.clientWidth || 960, height = Math.round(width * 9 / 16);
    renderer.setSize(width, height, false);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
  }

  // --- the time line: scrub bar, events, plots ----------------------------------------------------
  const scrub = root.querySelector('input.replay-scrub');
  const clock = root.querySelector('.replay-time');
  const playButton = root.querySelector('button.replay-play');
  const speedSelect = root.querySelector('select.replay-speed');
  scrub.max = String(frameCount - 1);

  const events = timeline.events;
  const marks = root.querySelector('.replay-events');
  events.forEach((e) => {
    const mark = document.createElement('button');
    mark.className = 'replay-event';
    mark.style.left = (100 * e.t / span) + '%';
    mark.title = e.t.toFixed(3) + ' s: ' + e.name + (e.detail ? ' (' + e.detail + ')' : '');
    mark.addEventListener('click', () => seek(e.t));
    marks.appendChild(mark);
  });

  const plots = [];
  const plotBox = root.querySelector('.replay-plots');
  timeline.curves.forEach((curve) => {
    const c = document.createElement('canvas');
    c.className = 'replay-plot';
    c.width = 460;
    c.height = 150;
    c.addEventListener('click', (ev) => {
      const box = c.getBoundingClientRect();
      seek(plotTime(c, (ev.clientX - box.left) * c.width / box.width));
    });
    plotBox.appendChild(c);
    plots.push({ canvas: c, curve: curve });
  });
  const kPlotMargin = { left: 46, right: 8, top: 18, bottom: 20 };
  function plotX(c, t) { return kPlotMargin.left + (c.width - kPlotMargin.left - kPlotMargin.right) * t / span; }
  function plotTime(c, x) {
    return Math.min(duration, Math.max(0, (x - kPlotMargin.left) / (c.width - kPlotMargin.left - kPlotMargin.right) * duration));
  }

  // A curve, its limit lines (always inside the frame: the range is padded around them), the events
  // and the current time.
  function drawPlot(plot, t) {
    const c = plot.canvas, g = c.getContext('2d'), v = plot.curve.values;
    let low = Infinity, high = -Infinity;
    v.forEach((y) => { low = Math.min(low, y); high = Math.max(high, y); });
    plot.curve.lines.forEach((l) => { low = Math.min(low, l.value); high = Math.max(high, l.value); });
    const pad = 0.08 * ((high - low) || 1);
    low -= pad; high += pad;
    const y = (value) => c.height - kPlotMargin.bottom - (c.height - kPlotMargin.top - kPlotMargin.bottom) * (value - low) / (high - low);
    g.clearRect(0, 0, c.width, c.height);
    g.fillStyle = '#fff';
    g.fillRect(0, 0, c.width, c.height);
    g.strokeStyle = '#bbb';
    g.strokeRect(kPlotMargin.left, kPlotMargin.top, c.width - kPlotMargin.left - kPlotMargin.right,
                 c.height - kPlotMargin.top - kPlotMargin.bottom);
    g.fillStyle = '#333';
    g.font = '12px sans-serif';
    g.fillText(plot.curve.title, kPlotMargin.left, 13);
    g.font = '10px sans-serif';
    g.fillText(String(Number(high.toPrecision(3))), 2, kPlotMargin.top + 8);  // three figures, no exponent
    g.fillText(String(Number(low.toPrecision(3))), 2, c.height - kPlotMargin.bottom);
    g.fillText('0 s', kPlotMargin.left, c.height - 6);
    g.fillText(duration.toFixed(1) + ' s', c.width - kPlotMargin.right - 34, c.height - 6);
    g.setLineDash([5, 4]);
    g.strokeStyle = '#777';
    plot.curve.lines.forEach((l) => {
      g.beginPath();
      g.moveTo(kPlotMargin.left, y(l.value));
      g.lineTo(c.width - kPlotMargin.right, y(l.value));
      g.stroke();
      g.fillText(l.label, kPlotMargin.left + 4, y(l.value) - 3);
    });
    g.strokeStyle = '#b3261e';
    g.setLineDash([2, 3]);
    events.forEach((e) => { g.beginPath(); g.moveTo(plotX(c, e.t), kPlotMargin.top); g.lineTo(plotX(c, e.t), c.height - kPlotMargin.bottom); g.stroke(); });
    g.setLineDash([]);
    g.strokeStyle = '#1f77b4';
    g.lineWidth = 1.5;
    g.beginPath();
    v.forEach((value, k) => { const x = plotX(c, times[k]); if (k) g.lineTo(x, y(value)); else g.moveTo(x, y(value)); });
    g.stroke();
    g.lineWidth = 1;
    g.strokeStyle = '#000';
    g.beginPath();
    g.moveTo(plotX(c, t), kPlotMargin.top);
    g.lineTo(plotX(c, t), c.height - kPlotMargin.bottom);
    g.stroke();
  }

  // --- playing ------------------------------------------------------------------------------------
  let frame = 0, playing = false, playClock = 0, lastWall = null;
  function show(k) {
    frame = Math.max(0, Math.min(frameCount - 1, k));
    poseFrame(frame);
    // The view follows the vehicle: camera and orbit target move with the centre of the shapes.
    const shift = centre.clone().sub(lastCentre);
    camera.position.add(shift);
    if (controls) { controls.target.add(shift); controls.update(); } else { camera.lookAt(centre); }
    lastCentre.copy(centre);
    renderer.render(world, camera);
    scrub.value = String(frame);
    clock.textContent = times[frame].toFixed(2) + ' s / ' + duration.toFixed(2) + ' s';
    plots.forEach((p) => drawPlot(p, times[frame]));
  }
  function frameAt(t) { return Math.round(t * scene.fps); }
  function seek(t) { playClock = Math.max(0, Math.min(duration, t)); show(frameAt(playClock)); }
  function tick(wall) {
    if (!playing) return;
    if (lastWall !== null) playClock += (wall - lastWall) / 1000 * Number(speedSelect.value);
    lastWall = wall;
    if (playClock >= duration) { playClock = duration; setPlaying(false); }
    show(frameAt(playClock));
    if (playing) requestAnimationFrame(tick);
  }
  function setPlaying(on) {
    if (on && playClock >= duration) playClock = 0;
    playing = on;
    lastWall = null;
    playButton.textContent = on ? 'Pause' : 'Play';
    if (on) requestAnimationFrame(tick);
  }
  playButton.addEventListener('click', () => setPlaying(!playing));
  scrub.addEventListener('input', () => { setPlaying(false); playClock = times[Number(scrub.value)]; show(Number(scrub.value)); });
  if (controls) controls.addEventListener('change', () => renderer.render(world, camera));
  window.addEventListener('resize', () => { resize(); show(frame); });

  api.seek = (t) => { setPlaying(false); seek(t); return times[frame]; };
  api.play = () => setPlaying(true);
  api.pause = () => setPlaying(false);
  // The drawn picture read back: its size, the share of pixels that differ from the background, and
  // a hash of all of them (two different frames give two different hashes).
  api.pixelStats = () => {
    const gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const pixels = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const bg = [style.background[0], style.background[1], style.background[2]].map((c) => Math.round(255 * c));
    let differing = 0, hash = 2166136261;
    for (let i = 0; i < pixels.length; i += 4) {
      if (Math.abs(pixels[i] - bg[0]) + Math.abs(pixels[i + 1] - bg[1]) + Math.abs(pixels[i + 2] - bg[2]) > 6) ++differing;
      hash = Math.imul(hash ^ pixels[i] ^ (pixels[i + 1] << 8) ^ (pixels[i + 2] << 16), 16777619) >>> 0;
    }
    return { width: w, height: h, nonBackground: differing / (w * h), hash: hash };
  };
  resize();
  show(0);
})();
