// The page of `cuik view` (docs/viewer.md): a configuration-space view (boxes, atlas, tree and path
// projected on three chosen variables) and a mechanism view (the world's links at the poses that
// `cuik view` computed for every frame). Layers carry all their coordinates, so changing the
// projection only rebuilds geometry here. Exposes window.cuikViewer for the browser test.

const LAYER_COLOURS = { boxes: 0x3b73c4, atlas: 0xd08a20, tree: [0x2a9d4b, 0xb5482e], path: 0xd11f1f };
const NONE = '';  // the projection choice "(none)": coordinate 0

export function start(THREE, OrbitControls, data) {
  const $ = (id) => document.getElementById(id);
  const layerNames = ['boxes', 'atlas', 'tree', 'path'].filter((n) => data[n]);
  const mech = data.mechanism || null;
  const frames = mech ? mech.frames : [];
  $('title').textContent = data.title || 'cuik view';
  $('summary').textContent = Summary(data, layerNames, frames.length);

  const cspace = layerNames.length ? MakeView(THREE, OrbitControls, $('cspace'), $('cspace-view'), true)
                                   : null;
  const mview = mech ? MakeView(THREE, OrbitControls, $('mechanism'), $('mechanism-view'), false) : null;
  if (!cspace) { $('cspace-view').remove(); $('projection-controls').style.display = 'none'; }
  if (!mview) $('mechanism-view').remove();

  // ---- configuration space -------------------------------------------------------------------
  const variables = [];
  for (const n of layerNames)
    for (const v of data[n].variables) if (!variables.includes(v)) variables.push(v);
  const selects = ['var-x', 'var-y', 'var-z'].map((id) => $(id));
  const defaults = ChooseDefaults(data.defaults || [], variables, Spread(data, layerNames));
  selects.forEach((s, i) => {
    for (const v of [NONE, ...variables]) {
      const o = document.createElement('option');
      o.value = v;
      o.textContent = v === NONE ? '(none)' : v;
      s.appendChild(o);
    }
    s.value = defaults[i];
    s.addEventListener('change', () => { BuildCspace(); cspace.fit(); PlaceMarker(); });
  });

  const visible = {};
  const layerBox = $('layers');
  for (const n of [...layerNames, ...(mech ? ['mechanism'] : [])]) {
    visible[n] = true;
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = true;
    box.id = 'layer-' + n;
    box.addEventListener('change', () => { visible[n] = box.checked; ApplyVisibility(); });
    label.append(box, ' ' + n);
    const note = document.createElement('span');
    note.className = 'note';
    note.id = 'layer-note-' + n;
    label.append(' ', note);
    layerBox.appendChild(label);
  }

  const opacity = $('opacity');
  const groups = {};  // layer name -> THREE.Group in the configuration-space scene
  let marker = null;  // the current frame's point in the configuration space

  function Projection() { return selects.map((s) => s.value); }

  // Indices of the projected variables in a layer, or null when it lacks one of them.
  function LayerAxes(layer) {
    const axes = Projection().map((v) => (v === NONE ? -1 : layer.variables.indexOf(v)));
    return axes.some((a, i) => a < 0 && Projection()[i] !== NONE) ? null : axes;
  }
  const Pick = (x, axes) => axes.map((a) => (a < 0 ? 0 : x[a]));

  function BuildCspace() {
    if (!cspace) return;
    cspace.clear();
    for (const k of Object.keys(groups)) delete groups[k];
    const alpha = Number(opacity.value);
    const missing = [];
    for (const n of layerNames) {
      const layer = data[n];
      const axes = LayerAxes(layer);
      $('layer-note-' + n).textContent = axes ? '' : '(lacks a projected variable)';
      if (!axes) { missing.push(n); continue; }
      const g = new THREE.Group();
      if (n === 'boxes') AddBoxes(THREE, g, layer, axes, alpha);
      if (n === 'atlas') AddAtlas(THREE, g, layer, axes, alpha);
      if (n === 'tree') AddTree(THREE, g, layer, axes);
      if (n === 'path') AddPath(THREE, g, layer, axes);
      groups[n] = g;
      cspace.scene.add(g);
    }
    $('projection-note').textContent = missing.length ? 'not drawn: ' + missing.join(', ') : '';
    const sphere = new THREE.SphereGeometry(1, 16, 12);
    marker = new THREE.Mesh(sphere, new THREE.MeshPhongMaterial({ color: 0xffc400, emissive: 0x553300 }));
    marker.visible = false;
    cspace.overlay.add(marker);
    cspace.setAxes(Projection().map((v) => (v === NONE ? '' : v)));
    ApplyVisibility();
    PlaceMarker();
  }

  function ApplyVisibility() {
    for (const n of layerNames) if (groups[n]) groups[n].visible = visible[n];
    if (mview) mview.scene.visible = visible.mechanism !== false;
    if (cspace) cspace.render();
    if (mview) mview.render();
  }

  opacity.addEventListener('input', () => {
    const a = Number(opacity.value);
    for (const n of ['boxes', 'atlas']) {
      if (!groups[n]) continue;
      groups[n].traverse((o) => {
        if (o.material && o.material.userData.translucent) {
          o.material.opacity = a;
          o.material.transparent = a < 1;
          o.material.depthWrite = a >= 1;
          o.material.needsUpdate = true;
        }
      });
    }
    if (cspace) cspace.render();
  });

  // ---- mechanism and animation ---------------------------------------------------------------
  const linkGroups = mech ? BuildMechanism(THREE, mview.scene, mech) : [];
  const slider = $('frame');
  const play = $('play');
  let frame = 0;
  let playing = false;
  let last = 0;
  if (!mech || frames.length <= 1) {  // nothing to animate ("rest": one configuration)
    $('animation-controls').style.display = 'none';
  } else {
    slider.max = String(frames.length - 1);
    $('frame-note').textContent = mech.frame_source === 'path'
        ? 'frames: the steps of the path' : 'frames: the solution boxes (their centres)';
  }
  if (!data.boxes && !data.atlas) $('opacity-controls').style.display = 'none';

  function SetFrame(f, quiet) {
    frame = Math.max(0, Math.min(frames.length - 1, f | 0));
    slider.value = String(frame);
    $('frame-label').textContent = `frame ${frame + 1} / ${frames.length}`;
    const poses = frames[frame];
    const m = new THREE.Matrix4();
    linkGroups.forEach((g, l) => {
      const p = poses[l];
      m.set(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], p[10], p[11], 0, 0, 0, 1);
      g.matrix.copy(m);
      g.matrixWorldNeedsUpdate = true;
    });
    if (quiet) return;
    PlaceMarker();
    if (mview) mview.render();
  }

  // The point of the current frame in the projected space (the path step or the box centre).
  function PlaceMarker() {
    if (!marker || !mech || frames.length === 0) return;
    const layer = data[mech.frame_source];
    const axes = layer && LayerAxes(layer);
    if (!axes) { marker.visible = false; cspace.render(); return; }
    const item = mech.frame_items[frame];  // the step or box the frame shows
    const x = mech.frame_source === 'path'
        ? layer.points[item] : layer.lo[item].map((lo, i) => (lo + layer.hi[item][i]) / 2);
    marker.position.set(...Pick(x, axes));
    marker.scale.setScalar(cspace.size() * 0.025);
    marker.visible = true;
    cspace.render();
  }

  slider.addEventListener('input', () => SetFrame(Number(slider.value)));
  play.addEventListener('click', () => {
    playing = !playing;
    play.textContent = playing ? 'Pause' : 'Play';
    last = performance.now();
    if (playing) requestAnimationFrame(Tick);
  });
  // About 25 frames a second, whatever the display's rate; loops at the end.
  function Tick(now) {
    if (!playing) return;
    if (now - last >= 40) {
      last = now;
      SetFrame(frame + 1 < frames.length ? frame + 1 : 0);
    }
    requestAnimationFrame(Tick);
  }

  // The box the mechanism sweeps over (up to 24 frames sampled), so that it stays in view.
  function MechanismBox() {
    const box = new THREE.Box3();
    const samples = Math.min(frames.length, 24);
    for (let i = 0; i < samples; ++i) {
      SetFrame(Math.round((i * (frames.length - 1)) / Math.max(1, samples - 1)), true);
      mview.scene.updateMatrixWorld(true);
      box.expandByObject(mview.scene);
    }
    SetFrame(0, true);
    return box;
  }
  let mechanismBox = null;

  $('reset').addEventListener('click', () => {
    if (cspace) cspace.fit();
    if (mview) mview.fit(mechanismBox);
  });

  BuildCspace();
  if (cspace) cspace.fit();
  if (mech && frames.length) {
    mechanismBox = MechanismBox();
    mview.fit(mechanismBox);
    SetFrame(0);
  } else if (mview) {
    mview.fit();
  }

  window.cuikViewer = {
    ready: true,
    frames: frames.length,
    layers: layerNames,
    setFrame: (f) => SetFrame(f),
    frame: () => frame,
  };
}

function Summary(data, layers, frameCount) {
  const parts = [];
  if (data.boxes) parts.push(`${data.boxes.lo.length} boxes`);
  if (data.atlas) parts.push(`${data.atlas.charts} charts`);
  if (data.tree) parts.push(`${data.tree.nodes.length} tree nodes`);
  if (data.path) parts.push(`${data.path.points.length} path steps`);
  if (data.mechanism) parts.push(`${data.mechanism.links.length} links, ${frameCount} frames`);
  return parts.join(' · ');
}

// The variables asked for (--vars), then the first ones that vary in the data, then any.
function ChooseDefaults(wanted, variables, spread) {
  const chosen = wanted.filter((v) => variables.includes(v)).slice(0, 3);
  for (const v of variables) if (chosen.length < 3 && !chosen.includes(v) && spread[v] > 1e-9) chosen.push(v);
  for (const v of variables) if (chosen.length < 3 && !chosen.includes(v)) chosen.push(v);
  while (chosen.length < 3) chosen.push(NONE);
  return chosen;
}

// Per variable name, the width of the values the layers give it (max - min).
function Spread(data, layerNames) {
  const lo = {}, hi = {};
  const see = (names, x) => names.forEach((n, i) => {
    lo[n] = Math.min(lo[n] ?? Infinity, x[i]);
    hi[n] = Math.max(hi[n] ?? -Infinity, x[i]);
  });
  for (const n of layerNames) {
    const l = data[n];
    const points = n === 'boxes' ? [...l.lo, ...l.hi] : n === 'path' ? l.points : n === 'tree' ? l.nodes
                 : [...l.points, ...l.polygons.flat(), ...l.segments.flat()];
    for (const x of points) see(l.variables, x);
  }
  const spread = {};
  for (const v of Object.keys(lo)) spread[v] = hi[v] - lo[v];
  return spread;
}

// ---- a canvas with a scene, a camera and orbit controls, rendered on demand -------------------
function MakeView(THREE, OrbitControls, canvas, container, bounds) {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xffffff);
  const scene = new THREE.Scene();
  const root = new THREE.Scene();  // scene + lights and helpers that the layer toggles leave alone
  root.add(scene);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  camera.up.set(0, 0, 1);
  root.add(camera);
  root.add(new THREE.HemisphereLight(0xffffff, 0x666666, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(1, 2, 3);
  camera.add(sun);
  const helpers = new THREE.Group();
  root.add(helpers);
  const overlay = new THREE.Group();  // drawn, but not framed by fit (the frame marker)
  root.add(overlay);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;
  const labels = [];
  let extent = 1;

  const view = {
    scene,
    overlay,
    resize() {
      const w = container.clientWidth, h = container.clientHeight;
      if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) ||
          canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
        renderer.setSize(w, h, false);
        camera.aspect = w / Math.max(1, h);
        camera.updateProjectionMatrix();
      }
    },
    render() {
      view.resize();
      renderer.render(root, camera);
      PlaceLabels();
    },
    clear() {
      for (const c of [...scene.children, ...overlay.children]) {
        c.removeFromParent();
        c.traverse((o) => { if (o.geometry) o.geometry.dispose(); if (o.material) o.material.dispose(); });
      }
    },
    size: () => extent,
    // Frames the camera on what the scene holds (the bounding sphere, seen from above and aside).
    fit(given) {
      const box = given ? given.clone() : new THREE.Box3().setFromObject(scene);
      if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
      const centre = box.getCenter(new THREE.Vector3());
      extent = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-6);
      view.resize();
      const half = Math.atan(Math.tan((camera.fov * Math.PI) / 360) * Math.min(1, camera.aspect));
      const d = (extent / Math.sin(half)) * 1.1;
      camera.near = d / 100;
      camera.far = d * 100;
      camera.position.copy(centre).add(new THREE.Vector3(0.55, -0.75, 0.45).normalize().multiplyScalar(d));
      camera.updateProjectionMatrix();
      controls.target.copy(centre);
      controls.update();
      view.setHelpers(box);
      view.render();
    },
    axisNames: ['', '', ''],
    setAxes(names) { view.axisNames = names; },
    setHelpers(box) {
      helpers.clear();
      if (!bounds) {  // the mechanism: the world frame's axes
        const axes = new THREE.AxesHelper(extent * 0.25);
        helpers.add(axes);
        return;
      }
      helpers.add(new THREE.Box3Helper(box, 0xbbbbbb));
      for (const l of labels) l.remove();
      labels.length = 0;
      view.axisNames.forEach((name, i) => {
        if (!name) return;
        const p = box.min.clone();
        p.setComponent(i, box.max.getComponent(i));
        const q = box.min.clone();
        const edge = new THREE.BufferGeometry().setFromPoints([q, p]);
        helpers.add(new THREE.Line(edge, new THREE.LineBasicMaterial({ color: [0xcc2222, 0x22aa22, 0x2244cc][i] })));
        const div = document.createElement('div');
        div.className = 'axis';
        div.style.color = ['#c22', '#282', '#24c'][i];
        div.textContent = `${'XYZ'[i]}: ${name}`;
        container.appendChild(div);
        labels.push(Object.assign(div, { anchor: p }));
      });
    },
  };

  function PlaceLabels() {
    const w = container.clientWidth, h = container.clientHeight;
    for (const l of labels) {
      const p = l.anchor.clone().project(camera);
      l.style.display = p.z < 1 ? '' : 'none';
      l.style.left = `${((p.x + 1) / 2) * w + 4}px`;
      l.style.top = `${((1 - p.y) / 2) * h - 8}px`;
    }
  }

  controls.addEventListener('change', () => view.render());
  new ResizeObserver(() => view.render()).observe(container);
  return view;
}

// ---- configuration-space layers ---------------------------------------------------------------
function TranslucentMaterial(THREE, colour, alpha) {
  const m = new THREE.MeshPhongMaterial({ color: colour, transparent: alpha < 1, opacity: alpha,
                                          depthWrite: alpha >= 1, side: THREE.DoubleSide });
  m.userData.translucent = true;
  return m;
}

// One instanced unit cube per box, scaled to its projected sides (degenerate sides get a sliver,
// so that the boxes of a path or of point solutions stay visible).
function AddBoxes(THREE, group, layer, axes, alpha) {
  const n = layer.lo.length;
  if (n === 0) return;
  const lo = layer.lo.map((b) => axes.map((a) => (a < 0 ? 0 : b[a])));
  const hi = layer.hi.map((b) => axes.map((a) => (a < 0 ? 0 : b[a])));
  let span = 1e-9;  // (loops: spreading 10^5 boxes into Math.max overflows the stack)
  for (let i = 0; i < 3; ++i) {
    let a = Infinity, b = -Infinity;
    for (let k = 0; k < n; ++k) a = Math.min(a, lo[k][i]), b = Math.max(b, hi[k][i]);
    span = Math.max(span, b - a);
  }
  const sliver = span * 0.004;
  const mesh = new THREE.InstancedMesh(new THREE.BoxGeometry(1, 1, 1),
                                       TranslucentMaterial(THREE, LAYER_COLOURS.boxes, alpha), n);
  const m = new THREE.Matrix4();
  for (let b = 0; b < n; ++b) {
    const size = [0, 1, 2].map((i) => Math.max(hi[b][i] - lo[b][i], sliver));
    m.makeScale(...size);
    m.setPosition(...[0, 1, 2].map((i) => (lo[b][i] + hi[b][i]) / 2));
    mesh.setMatrixAt(b, m);
  }
  mesh.computeBoundingBox();
  mesh.computeBoundingSphere();
  group.add(mesh);
}

// Charts of a 2-D atlas as their polygons (fans from the first vertex: they are convex), of a
// 1-D atlas as segments, and of higher dimensions (and singular charts) as their centres.
function AddAtlas(THREE, group, layer, axes, alpha) {
  const pick = (x) => axes.map((a) => (a < 0 ? 0 : x[a]));
  const tri = [], edges = [], dots = [];
  for (const poly of layer.polygons) {
    const p = poly.map(pick);
    for (let i = 1; i + 1 < p.length; ++i) tri.push(...p[0], ...p[i], ...p[i + 1]);
    for (let i = 0; i < p.length; ++i) edges.push(...p[i], ...p[(i + 1) % p.length]);
  }
  for (const s of layer.segments) edges.push(...pick(s[0]), ...pick(s[1]));
  for (const c of layer.points) dots.push(...pick(c));
  const colour = LAYER_COLOURS.atlas;
  if (tri.length) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(tri, 3));
    g.computeVertexNormals();
    group.add(new THREE.Mesh(g, TranslucentMaterial(THREE, colour, alpha)));
  }
  if (edges.length) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(edges, 3));
    group.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: 0x7a4d08 })));
  }
  if (dots.length) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(dots, 3));
    group.add(new THREE.Points(g, new THREE.PointsMaterial({ color: colour, size: 4, sizeAttenuation: false })));
  }
}

// Every node joined to its parent; tree 0 (from the start) and tree 1 (from the goal) coloured apart.
function AddTree(THREE, group, layer, axes) {
  const pick = (x) => axes.map((a) => (a < 0 ? 0 : x[a]));
  const byTree = [[], []];
  layer.nodes.forEach((x, i) => {
    const p = layer.parents[i];
    if (p >= 0) byTree[layer.trees[i] ? 1 : 0].push(...pick(layer.nodes[p]), ...pick(x));
  });
  byTree.forEach((pos, t) => {
    if (!pos.length) return;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
    group.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: LAYER_COLOURS.tree[t] })));
  });
  const dots = [];
  for (const x of layer.nodes) dots.push(...pick(x));
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(dots, 3));
  group.add(new THREE.Points(g, new THREE.PointsMaterial({ color: 0x333333, size: 2, sizeAttenuation: false })));
}

// The path as a tube (WebGL lines are one pixel wide) through its steps.
function AddPath(THREE, group, layer, axes) {
  const pts = layer.points.map((x) => new THREE.Vector3(...axes.map((a) => (a < 0 ? 0 : x[a]))));
  if (pts.length < 2) return;
  const curve = new THREE.CurvePath();
  for (let i = 0; i + 1 < pts.length; ++i)
    if (pts[i].distanceTo(pts[i + 1]) > 0) curve.add(new THREE.LineCurve3(pts[i], pts[i + 1]));
  const span = new THREE.Box3().setFromPoints(pts).getSize(new THREE.Vector3()).length();
  if (curve.curves.length && span > 0) {
    const tube = new THREE.TubeGeometry(curve, Math.min(4000, curve.curves.length * 2), span * 0.004, 6, false);
    group.add(new THREE.Mesh(tube, new THREE.MeshPhongMaterial({ color: LAYER_COLOURS.path })));
  }
  group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
                           new THREE.LineBasicMaterial({ color: LAYER_COLOURS.path })));
}

// ---- the mechanism ----------------------------------------------------------------------------
// A group per link (its matrix set per frame) holding the link's shapes; obstacles stay put.
function BuildMechanism(THREE, scene, mech) {
  const groups = mech.links.map((link) => {
    const g = new THREE.Group();
    g.name = link.name;
    g.matrixAutoUpdate = false;
    for (const s of link.shapes) { const o = ShapeObject(THREE, s); if (o) g.add(o); }
    scene.add(g);
    return g;
  });
  for (const s of mech.obstacles) { const o = ShapeObject(THREE, s); if (o) scene.add(o); }
  return groups;
}

function ShapeObject(THREE, s) {
  const colour = new THREE.Color(...s.color);
  const material = new THREE.MeshPhongMaterial({ color: colour, side: THREE.DoubleSide,
                                                 flatShading: s.kind === 'mesh' || s.kind === 'prism' });
  const V = (p) => new THREE.Vector3(...p);
  const seg = Math.max(8, s.granularity || 24);
  switch (s.kind) {
    case 'box': {
      const a = V(s.points[0]), b = V(s.points[1]);
      const size = b.clone().sub(a).toArray().map(Math.abs);
      const mesh = new THREE.Mesh(new THREE.BoxGeometry(...size), material);
      mesh.position.copy(a.add(b).multiplyScalar(0.5));
      return mesh;
    }
    case 'sphere': {
      const mesh = new THREE.Mesh(new THREE.SphereGeometry(s.radius, seg, Math.max(6, seg / 2)), material);
      mesh.position.copy(V(s.points[0]));
      return mesh;
    }
    case 'cylinder': {  // three's cylinders run along +Y about the origin
      const a = V(s.points[0]), b = V(s.points[1]);
      const axis = b.clone().sub(a);
      const mesh = new THREE.Mesh(new THREE.CylinderGeometry(s.radius, s.radius, axis.length(), seg), material);
      mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.clone().normalize());
      mesh.position.copy(a.add(b).multiplyScalar(0.5));
      return mesh;
    }
    case 'prism': {
      const [p0, p1, p2] = s.points.map(V);
      const n = p1.clone().sub(p0).cross(p2.clone().sub(p0)).normalize().multiplyScalar(s.height);
      const top = [p0, p1, p2].map((p) => p.clone().add(n));
      const verts = [p0, p1, p2, ...top].map((p) => p.toArray());
      const faces = [[0, 2, 1], [3, 4, 5], [0, 1, 4, 3], [1, 2, 5, 4], [2, 0, 3, 5]];
      return new THREE.Mesh(PolygonGeometry(THREE, verts, faces), material);
    }
    case 'mesh':
      return new THREE.Mesh(PolygonGeometry(THREE, s.vertices, s.faces), material);
    case 'line':
    case 'segments':
      return new THREE.Line(new THREE.BufferGeometry().setFromPoints(s.points.map(V)),
                            new THREE.LineBasicMaterial({ color: colour }));
    default:
      return null;
  }
}

// Faces split into fans from their first vertex; non-indexed, so flat normals per face.
function PolygonGeometry(THREE, vertices, faces) {
  const pos = [];
  for (const f of faces)
    for (let i = 1; i + 1 < f.length; ++i) pos.push(...vertices[f[0]], ...vertices[f[i]], ...vertices[f[i + 1]]);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  g.computeVertexNormals();
  return g;
}
