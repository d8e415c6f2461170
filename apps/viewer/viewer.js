// The cgrasp viewer: the table from above (x right, z up, as the paper's figures), the
// objects, the grasp circles and the arm animated along its timed trajectory. Everything
// it shows comes from the JSON block the page carries; nothing is fetched.
(function () {
  'use strict';

  const data = JSON.parse(document.getElementById('cgrasp-data').textContent);

  // The paper's section colours (section 1 black, 2 red, 3 green), as the SVGs have them.
  const SECTION_COLOURS = ['#000000', '#d62728', '#2ca02c', '#1f77b4', '#9467bd'];
  const SECTION_EDGES = ['#000000', '#8c1a1b', '#1b6b1b', '#134b73', '#5e3f7a'];
  const BACKGROUND = '#ffffff';
  const GRID = '#e9edf2';
  const TARGET_STROKE = '#d9822b';
  const TARGET_FILL = '#f7d9b5';
  const OBJECT_STROKE = '#555555';
  const OBJECT_FILL = '#d0d0d0';
  const DETECTED = '#1f77b4';
  const CIRCLE = '#2ca02c';
  const GHOST = '#7b3fa0';
  const MARGIN = {left: 64, right: 18, top: 18, bottom: 52};

  // ---- constant-curvature kinematics (CONVENTIONS.md §1), as kinematics/ computes it ----

  // sin(x)/x with the same Taylor series below 1e-3 as Sinc.h, so kappa = 0 is exact.
  function sinc(x) {
    if (Math.abs(x) < 1e-3) {
      const x2 = x * x;
      return 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0));
    }
    return Math.sin(x) / x;
  }

  // The pose a distance s further along an arc of curvature kappa:
  // p' = p + s sinc(kappa s / 2) t(psi + kappa s / 2), t(psi) = (-sin psi, cos psi).
  function advance(pose, kappa, s) {
    const half = 0.5 * kappa * s;
    const chord = s * sinc(half);
    const a = pose.psi + half;
    return {x: pose.x - chord * Math.sin(a), z: pose.z + chord * Math.cos(a), psi: pose.psi + kappa * s};
  }

  // Base pose, then each section's tip.
  function sectionTips(q) {
    const tips = [{x: 0, z: 0, psi: 0}];
    for (let i = 0; i < q.kappa.length; ++i) tips.push(advance(tips[i], q.kappa[i], q.length[i]));
    return tips;
  }

  // Each section's backbone as a polyline of `samples` + 1 points, base first.
  function backbone(q, samples) {
    const tips = sectionTips(q);
    const sections = [];
    for (let i = 0; i < q.kappa.length; ++i) {
      const pts = [];
      for (let k = 0; k <= samples; ++k) pts.push(advance(tips[i], q.kappa[i], q.length[i] * k / samples));
      sections.push(pts);
    }
    return sections;
  }

  // ---- time: the configuration at time t, linear between the bracketing samples ----

  function configurationAt(series, t) {
    const n = series.length;
    if (t <= series[0].time) return {kappa: series[0].kappa.slice(), length: series[0].length.slice()};
    if (t >= series[n - 1].time) return {kappa: series[n - 1].kappa.slice(), length: series[n - 1].length.slice()};
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (series[mid].time <= t) lo = mid; else hi = mid;
    }
    const a = series[lo], b = series[hi];
    const span = b.time - a.time;
    const u = span > 0 ? (t - a.time) / span : 0;
    const lerp = (x, y) => x.map((v, i) => v + (y[i] - v) * u);
    return {kappa: lerp(a.kappa, b.kappa), length: lerp(a.length, b.length)};
  }

  // Without a trajectory the page still shows the arm where the scene starts it.
  const trajectory = data.trajectory.length > 0 ? data.trajectory
    : [{time: 0, kappa: data.start.kappa, length: data.start.length}];
  const measured = data.measured;
  const duration = trajectory[trajectory.length - 1].time;
  const radii = data.arm.sections.map((s) => s.radius);

  // ---- the window: everything drawn, at one scale for x and z ----

  function sceneBounds() {
    let lo = [-0.1, -0.08], hi = [0.1, 0.1];
    const grow = (x, z, r) => {
      lo = [Math.min(lo[0], x - r), Math.min(lo[1], z - r)];
      hi = [Math.max(hi[0], x + r), Math.max(hi[1], z + r)];
    };
    for (const o of data.objects) {
      if (o.circle) grow(o.circle.center[0], o.circle.center[1], o.circle.radius);
      else for (const v of o.polygon) grow(v[0], v[1], 0);
    }
    for (const o of data.detected) for (const v of o.polygon) grow(v[0], v[1], 0);
    if (data.grasp) for (const c of data.grasp.circles) grow(c.center[0], c.center[1], c.radius);
    const every = (series) => {
      const step = Math.max(1, Math.floor(series.length / 200));
      for (let k = 0; k < series.length; k += step) addArm(series[k]);
      addArm(series[series.length - 1]);
    };
    const addArm = (q) => {
      backbone(q, 8).forEach((pts, i) => pts.forEach((p) => grow(p.x, p.z, radii[i])));
    };
    every(trajectory);
    if (measured.length > 0) every(measured);
    const pad = 0.06;
    return {lo: [lo[0] - pad, lo[1] - pad], hi: [hi[0] + pad, hi[1] + pad]};
  }

  const bounds = sceneBounds();
  const canvas = document.getElementById('view');
  const ctx = canvas.getContext('2d', {willReadFrequently: true});
  let view = null;  // {scale: px per m, ox, oy: page position of the origin, width, height, dpr}

  function layout() {
    const holder = document.getElementById('stage');
    const cssW = Math.max(320, holder.clientWidth);
    const cssH = Math.max(320, holder.clientHeight);
    const dpr = window.devicePixelRatio || 1;
    canvas.style.width = cssW + 'px';
    canvas.style.height = cssH + 'px';
    canvas.width = Math.round(cssW * dpr);
    canvas.height = Math.round(cssH * dpr);
    const plotW = cssW - MARGIN.left - MARGIN.right;
    const plotH = cssH - MARGIN.top - MARGIN.bottom;
    const w = bounds.hi[0] - bounds.lo[0], h = bounds.hi[1] - bounds.lo[1];
    const scale = Math.min(plotW / w, plotH / h);
    const cx = 0.5 * (bounds.lo[0] + bounds.hi[0]), cz = 0.5 * (bounds.lo[1] + bounds.hi[1]);
    view = {
      scale, dpr, width: cssW, height: cssH,
      ox: MARGIN.left + 0.5 * plotW - cx * scale,
      oy: MARGIN.top + 0.5 * plotH + cz * scale,
    };
  }

  // Table (x, z) in metres to CSS pixels: +x right, +z up.
  function toPage(x, z) {
    return [view.ox + x * view.scale, view.oy - z * view.scale];
  }
  function toWorld(u, v) {
    return [(u - view.ox) / view.scale, (view.oy - v) / view.scale];
  }

  // ---- drawing ----

  function pathOf(points) {
    ctx.beginPath();
    points.forEach((p, k) => {
      const [u, v] = toPage(p.x !== undefined ? p.x : p[0], p.z !== undefined ? p.z : p[1]);
      if (k === 0) ctx.moveTo(u, v); else ctx.lineTo(u, v);
    });
  }

  function niceStep(span, count) {
    const raw = span / count;
    const base = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const m of [1, 2, 5, 10]) if (m * base >= raw) return m * base;
    return 10 * base;
  }

  function formatMetres(v, step) {
    const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    return (Math.abs(v) < 1e-12 ? 0 : v).toFixed(digits);
  }

  function drawGridAndAxes() {
    const [x0, z1] = toWorld(MARGIN.left, MARGIN.top);
    const [x1, z0] = toWorld(view.width - MARGIN.right, view.height - MARGIN.bottom);
    const step = niceStep(Math.max(x1 - x0, z1 - z0), 8);
    ctx.save();
    ctx.beginPath();
    ctx.rect(MARGIN.left, MARGIN.top, view.width - MARGIN.left - MARGIN.right,
      view.height - MARGIN.top - MARGIN.bottom);
    ctx.clip();
    ctx.strokeStyle = GRID;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
      const [u] = toPage(x, 0);
      ctx.moveTo(Math.round(u) + 0.5, MARGIN.top);
      ctx.lineTo(Math.round(u) + 0.5, view.height - MARGIN.bottom);
    }
    for (let z = Math.ceil(z0 / step) * step; z <= z1; z += step) {
      const [, v] = toPage(0, z);
      ctx.moveTo(MARGIN.left, Math.round(v) + 0.5);
      ctx.lineTo(view.width - MARGIN.right, Math.round(v) + 0.5);
    }
    ctx.stroke();
    ctx.restore();

    ctx.strokeStyle = '#9aa3ad';
    ctx.lineWidth = 1;
    ctx.strokeRect(MARGIN.left + 0.5, MARGIN.top + 0.5, view.width - MARGIN.left - MARGIN.right - 1,
      view.height - MARGIN.top - MARGIN.bottom - 1);
    ctx.fillStyle = '#4a525b';
    ctx.font = '12px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
      const [u] = toPage(x, 0);
      ctx.fillText(formatMetres(x, step), u, view.height - MARGIN.bottom + 5);
    }
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (let z = Math.ceil(z0 / step) * step; z <= z1; z += step) {
      const [, v] = toPage(0, z);
      ctx.fillText(formatMetres(z, step), MARGIN.left - 6, v);
    }
    ctx.font = '13px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    ctx.fillText('x (m)', MARGIN.left + 0.5 * (view.width - MARGIN.left - MARGIN.right), view.height - 8);
    ctx.save();
    ctx.translate(16, MARGIN.top + 0.5 * (view.height - MARGIN.top - MARGIN.bottom));
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText('z (m)', 0, 0);
    ctx.restore();
  }

  function drawScaleBar() {
    const plotW = view.width - MARGIN.left - MARGIN.right;
    // The largest 1-2-5 length that takes at most a sixth of the plot's width.
    const span = plotW / view.scale / 6;
    const decade = Math.pow(10, Math.floor(Math.log10(span)));
    const metres = [5, 2, 1].map((m) => m * decade).find((m) => m <= span);
    const px = metres * view.scale;
    const u = view.width - MARGIN.right - 16 - px;
    const v = view.height - MARGIN.bottom - 18;
    ctx.fillStyle = 'rgba(255,255,255,0.85)';
    ctx.fillRect(u - 10, v - 24, px + 20, 34);
    ctx.strokeStyle = '#222';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(u, v - 5); ctx.lineTo(u, v); ctx.lineTo(u + px, v); ctx.lineTo(u + px, v - 5);
    ctx.stroke();
    ctx.fillStyle = '#222';
    ctx.font = '12px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    ctx.fillText(metres >= 0.1 ? metres.toFixed(1) + ' m' : Math.round(metres * 1000) + ' mm', u + 0.5 * px, v - 6);
  }

  function label(text, x, z, colour, align) {
    const [u, v] = toPage(x, z);
    ctx.font = '600 12px system-ui, sans-serif';
    ctx.textAlign = align || 'left';
    ctx.textBaseline = 'middle';
    ctx.lineWidth = 3;
    ctx.strokeStyle = 'rgba(255,255,255,0.9)';
    ctx.strokeText(text, u, v);
    ctx.fillStyle = colour;
    ctx.fillText(text, u, v);
  }

  // The area centroid of a polygon: where its label goes, inside the outline, which the
  // arm never enters, so the arm drawn over the objects never hides a label.
  function centroid(polygon) {
    let a = 0, cx = 0, cz = 0;
    polygon.forEach((p, k) => {
      const q = polygon[(k + 1) % polygon.length];
      const w = p[0] * q[1] - q[0] * p[1];
      a += w;
      cx += (p[0] + q[0]) * w;
      cz += (p[1] + q[1]) * w;
    });
    if (Math.abs(a) < 1e-15) return polygon[0];
    return [cx / (3 * a), cz / (3 * a)];
  }

  function drawObjects() {
    for (const o of data.objects) {
      ctx.lineWidth = o.target ? 2 : 1.4;
      ctx.strokeStyle = o.target ? TARGET_STROKE : OBJECT_STROKE;
      ctx.fillStyle = o.target ? TARGET_FILL : OBJECT_FILL;
      if (o.circle) {
        const [u, v] = toPage(o.circle.center[0], o.circle.center[1]);
        ctx.beginPath();
        ctx.arc(u, v, o.circle.radius * view.scale, 0, 2 * Math.PI);
      } else {
        pathOf(o.polygon);
        ctx.closePath();
      }
      ctx.fill();
      ctx.stroke();
    }
  }

  function drawObjectLabels() {
    for (const o of data.objects) {
      const [x, z] = o.circle ? o.circle.center : centroid(o.polygon);
      label(o.id, x, z + (o.target ? 0.016 : 0), o.target ? '#a85a12' : '#333', 'center');
      if (o.target) label('target', x, z - 0.016, '#a85a12', 'center');
    }
  }

  function drawDetected() {
    ctx.setLineDash([6, 4]);
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = DETECTED;
    for (const o of data.detected) {
      pathOf(o.polygon);
      ctx.closePath();
      ctx.stroke();
    }
    ctx.setLineDash([]);
  }

  // Detections the planning scene does not name the same way get their own label.
  function drawDetectedLabels() {
    const named = new Set(data.objects.map((o) => o.id));
    for (const o of data.detected) {
      if (named.has(o.id)) continue;
      const [x, z] = centroid(o.polygon);
      label(o.id, x, z, DETECTED, 'center');
    }
  }

  function drawGraspCircles() {
    if (!data.grasp) return;
    ctx.setLineDash([5, 4]);
    ctx.lineWidth = 1.3;
    ctx.strokeStyle = CIRCLE;
    data.grasp.circles.forEach((c) => {
      const [u, v] = toPage(c.center[0], c.center[1]);
      ctx.beginPath();
      ctx.arc(u, v, c.radius * view.scale, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.beginPath();
      ctx.arc(u, v, 2, 0, 2 * Math.PI);
      ctx.fillStyle = CIRCLE;
      ctx.fill();
    });
    ctx.setLineDash([]);
  }

  // Inside each circle, below its centre: the grasping configuration lies on the circle.
  function drawGraspCircleLabels() {
    if (!data.grasp) return;
    data.grasp.circles.forEach((c, k) => {
      const name = data.grasp.circles.length > 1 ? 'cir' + (k + 1) : 'object circle';
      label(name, c.center[0], c.center[1] - 0.55 * c.radius, '#1b6b1b', 'center');
    });
  }

  // The path the distal tip sweeps over the whole trajectory, for orientation.
  let tipTrace = null;
  function drawTipTrace() {
    if (tipTrace === null) {
      tipTrace = [];
      const step = Math.max(1, Math.floor(trajectory.length / 400));
      for (let k = 0; k < trajectory.length; k += step) tipTrace.push(sectionTips(trajectory[k]).pop());
      tipTrace.push(sectionTips(trajectory[trajectory.length - 1]).pop());
    }
    ctx.setLineDash([2, 4]);
    ctx.lineWidth = 1.2;
    ctx.strokeStyle = '#7a828c';
    pathOf(tipTrace);
    ctx.stroke();
    ctx.setLineDash([]);
  }

  // Each section's tube at true width, the distal section last so its end is on top.
  function drawTubes(q, colours, edges, alpha) {
    const pts = backbone(q, 48);
    ctx.save();
    ctx.globalAlpha = alpha;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    pts.forEach((section, i) => {
      pathOf(section);
      ctx.strokeStyle = edges[i % edges.length];
      ctx.lineWidth = 2 * radii[i] * view.scale + 2;
      ctx.stroke();
    });
    pts.forEach((section, i) => {
      pathOf(section);
      ctx.strokeStyle = colours[i % colours.length];
      ctx.lineWidth = 2 * radii[i] * view.scale;
      ctx.stroke();
    });
    ctx.restore();
    return pts;
  }

  function drawJoints(q) {
    const tips = sectionTips(q);
    for (let i = 1; i < tips.length - 1; ++i) {
      const [u, v] = toPage(tips[i].x, tips[i].z);
      ctx.beginPath();
      ctx.arc(u, v, 3.5, 0, 2 * Math.PI);
      ctx.fillStyle = '#ffffff';
      ctx.fill();
      ctx.lineWidth = 1.2;
      ctx.strokeStyle = '#333';
      ctx.stroke();
    }
  }

  // The mount the arm leaves along +z, drawn over the first section's rounded end.
  function drawBase() {
    const half = radii[0] + 0.02;
    const [u0, v0] = toPage(-half, 0);
    const [u1, v1] = toPage(half, -(radii[0] + 0.012));
    ctx.fillStyle = '#5b636b';
    ctx.fillRect(u0, v0, u1 - u0, v1 - v0);
    ctx.strokeStyle = '#2b3036';
    ctx.lineWidth = 1;
    ctx.strokeRect(u0 + 0.5, v0 + 0.5, u1 - u0 - 1, v1 - v0 - 1);
    label('base (origin)', half + 0.012, -0.5 * (radii[0] + 0.012), '#2b3036');
  }

  function drawGhost(q) {
    const colours = radii.map(() => GHOST);
    drawTubes(q, colours, colours, 0.28);
  }

  function drawGhostBackbone(q) {
    ctx.setLineDash([7, 5]);
    ctx.lineWidth = 2;
    ctx.strokeStyle = GHOST;
    backbone(q, 48).forEach((section) => {
      pathOf(section);
      ctx.stroke();
    });
    ctx.setLineDash([]);
  }

  // ---- state, controls, probe ----

  const slider = document.getElementById('time');
  const clock = document.getElementById('clock');
  const play = document.getElementById('play');
  const speed = document.getElementById('speed');
  let t = 0;
  let playing = false;
  let lastFrame = null;

  function fmt(v, d) {
    return (Math.abs(v) < 0.5 * Math.pow(10, -d) ? 0 : v).toFixed(d);
  }

  function showConfiguration(q, ghost) {
    const rows = q.kappa.map((k, i) => {
      const cells = ['<td><span class="sw" style="background:' + SECTION_COLOURS[i % 5] + '"></span>' + (i + 1) + '</td>',
        '<td>' + fmt(k, 3) + '</td>', '<td>' + fmt(q.length[i], 3) + '</td>'];
      if (ghost) cells.push('<td>' + fmt(ghost.kappa[i], 3) + '</td>', '<td>' + fmt(ghost.length[i], 3) + '</td>');
      return '<tr>' + cells.join('') + '</tr>';
    });
    document.getElementById('config-body').innerHTML = rows.join('');
  }

  function pixelAt(u, v) {
    const x = Math.round(u * view.dpr), y = Math.round(v * view.dpr);
    if (x < 0 || y < 0 || x >= canvas.width || y >= canvas.height) return null;
    return Array.from(ctx.getImageData(x, y, 1, 1).data);
  }

  const params = new URLSearchParams(location.search);
  new URLSearchParams(location.hash.replace(/^#/, '')).forEach((v, k) => params.set(k, v));
  const probePoint = params.has('probe') ? params.get('probe').split(',').map(Number) : null;

  // What the page drew, for a headless browser to read back (tests/apps/test_apps_viewer.cpp).
  function writeProbe(q, ghost) {
    const tips = sectionTips(q);
    const tip = tips[tips.length - 1];
    const [u, v] = toPage(tip.x, tip.z);
    const probe = {
      t, duration,
      kappa: q.kappa, length: q.length,
      tips: tips.map((p) => [p.x, p.z]),
      tip: [tip.x, tip.z],
      tip_px: [u, v],
      pixel_at_tip: pixelAt(u, v),
      scale: view.scale,
      window: [toWorld(MARGIN.left, view.height - MARGIN.bottom), toWorld(view.width - MARGIN.right, MARGIN.top)],
      objects: data.objects.length,
      detected: data.detected.length,
      grasp_circles: data.grasp ? data.grasp.circles.length : 0,
      ghost: null,
    };
    // Across the distal section at its middle: inside the tube, and just beyond its edge.
    const n = q.kappa.length - 1;
    const mid = advance(tips[n], q.kappa[n], 0.5 * q.length[n]);
    const normal = [-Math.cos(mid.psi), -Math.sin(mid.psi)];
    const across = (metres) => {
      const [au, av] = toPage(mid.x + metres * normal[0], mid.z + metres * normal[1]);
      return pixelAt(au, av);
    };
    const beyond = radii[n] + 4 / view.scale;
    probe.distal_tube = {
      radius: radii[n],
      inside: [across(0.8 * radii[n]), across(-0.8 * radii[n])],
      outside: [across(beyond), across(-beyond)],
    };
    if (ghost) {
      const g = sectionTips(ghost);
      probe.ghost = {kappa: ghost.kappa, length: ghost.length, tip: [g[g.length - 1].x, g[g.length - 1].z]};
    }
    if (probePoint && probePoint.length === 2 && probePoint.every(Number.isFinite)) {
      const [pu, pv] = toPage(probePoint[0], probePoint[1]);
      probe.probe_point = {world: probePoint, px: [pu, pv], pixel: pixelAt(pu, pv)};
    }
    document.getElementById('probe').textContent = JSON.stringify(probe);
  }

  function draw() {
    ctx.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    ctx.fillStyle = BACKGROUND;
    ctx.fillRect(0, 0, view.width, view.height);
    drawGridAndAxes();
    ctx.save();
    ctx.beginPath();
    ctx.rect(MARGIN.left, MARGIN.top, view.width - MARGIN.left - MARGIN.right,
      view.height - MARGIN.top - MARGIN.bottom);
    ctx.clip();
    drawObjects();
    drawDetected();
    drawGraspCircles();
    if (data.trajectory.length > 1) drawTipTrace();
    const q = configurationAt(trajectory, t);
    const ghost = measured.length > 0 ? configurationAt(measured, t) : null;
    if (ghost) drawGhost(ghost);
    drawTubes(q, SECTION_COLOURS, SECTION_EDGES, 1.0);
    drawJoints(q);
    if (ghost) drawGhostBackbone(ghost);
    drawBase();
    drawObjectLabels();
    drawDetectedLabels();
    drawGraspCircleLabels();
    ctx.restore();
    drawScaleBar();
    writeProbe(q, ghost);
    showConfiguration(q, ghost);
    clock.textContent = 't = ' + t.toFixed(2) + ' / ' + duration.toFixed(2) + ' s';
    slider.value = String(duration > 0 ? t / duration : 0);
  }

  function setTime(value) {
    t = Math.min(Math.max(value, 0), duration);
    draw();
  }

  function frame(now) {
    if (!playing) return;
    if (lastFrame !== null) {
      const dt = (now - lastFrame) / 1000;
      setTime(t + dt * Number(speed.value));
      if (t >= duration) {
        playing = false;
        play.textContent = '▶ Play';
      }
    }
    lastFrame = now;
    if (playing) requestAnimationFrame(frame);
  }

  function toggle() {
    if (duration <= 0) return;
    playing = !playing;
    play.textContent = playing ? '❚❚ Pause' : '▶ Play';
    if (playing) {
      if (t >= duration) setTime(0);
      lastFrame = null;
      requestAnimationFrame(frame);
    }
  }

  function buildPanel() {
    document.getElementById('title').textContent = data.title;
    document.title = data.title;
    const facts = document.getElementById('facts');
    for (const [key, value] of data.facts) {
      const dt = document.createElement('dt');
      dt.textContent = key;
      const dd = document.createElement('dd');
      dd.textContent = value;
      facts.append(dt, dd);
    }
    const legend = document.getElementById('legend');
    const item = (swatch, text) => {
      const li = document.createElement('li');
      const sw = document.createElement('span');
      sw.className = 'key';
      Object.assign(sw.style, swatch);
      li.append(sw, document.createTextNode(text));
      legend.append(li);
    };
    radii.forEach((r, i) => item({background: SECTION_COLOURS[i % 5], height: '8px'},
      'section ' + (i + 1) + ' (tube radius ' + (r * 1000).toFixed(0) + ' mm)'));
    if (data.objects.some((o) => o.target)) item({background: TARGET_FILL, border: '2px solid ' + TARGET_STROKE}, 'target ' + data.target);
    if (data.objects.some((o) => !o.target)) item({background: OBJECT_FILL, border: '1px solid ' + OBJECT_STROKE}, 'obstacle');
    if (data.detected.length > 0) item({border: '2px dashed ' + DETECTED}, 'detected outline');
    if (data.grasp) item({border: '2px dashed ' + CIRCLE, borderRadius: '50%'}, 'grasp circle' + (data.grasp.circles.length > 1 ? 's' : '') + ', case ' + data.grasp.case);
    if (data.trajectory.length > 1) item({borderTop: '2px dotted #7a828c', height: '0'}, 'distal tip over the trajectory');
    if (measured.length > 0) item({background: 'rgba(123,63,160,0.35)', borderTop: '2px dashed ' + GHOST}, 'measured state (ghost)');
    if (measured.length > 0) {
      document.getElementById('config-head').innerHTML =
        '<tr><th></th><th colspan="2">commanded</th><th colspan="2">measured</th></tr>' +
        '<tr><th>section</th><th>κ (1/m)</th><th>s (m)</th><th>κ (1/m)</th><th>s (m)</th></tr>';
    }
    const marks = document.getElementById('marks');
    if (duration > 0) {
      for (const wt of data.waypoint_times) {
        const m = document.createElement('span');
        m.style.left = (100 * wt / duration) + '%';
        m.title = 'waypoint at ' + wt.toFixed(2) + ' s';
        marks.append(m);
      }
    }
    slider.disabled = duration <= 0;
    play.disabled = duration <= 0;
    speed.disabled = duration <= 0;
  }

  buildPanel();
  layout();
  slider.addEventListener('input', () => setTime(Number(slider.value) * duration));
  play.addEventListener('click', toggle);
  document.addEventListener('keydown', (e) => {
    if (e.code === 'Space' && e.target === document.body) {
      e.preventDefault();
      toggle();
    }
  });
  window.addEventListener('resize', () => {
    layout();
    draw();
  });
  const t0 = params.has('t') ? Number(params.get('t')) : 0;
  setTime(Number.isFinite(t0) ? t0 : 0);
})();
