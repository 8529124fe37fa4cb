// apart's exploded-view page (written by `apart explode`): the plan's glTF scene with its
// animation, a step slider, play/pause, the current step's part, tool and direction, and a label
// with a leader line on every part (its removal step and name). The camera frames what is in
// view at the current step; `?step=N` opens at a step, `&figure=1` drops the controls for a
// picture (the PNG `apart explode --png` takes). The page carries its data
// (window.APART_EXPLODED) and this bundle inline, so it opens from disk with no server and no
// network. Without WebGL the controls and texts still work.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const data = window.APART_EXPLODED;
const extras = data.gltf.extras || {};
const plan = extras.plan || [];
const parts = extras.parts || [];
const perStep = extras.seconds_per_step || 1;
const end = plan.length * perStep;
const $ = (id) => document.getElementById(id);
const query = new URLSearchParams(window.location.search);
const figure = query.get('figure') === '1';
if (figure) document.body.classList.add('figure');

// The assembly order is the plan reversed.
for (const s of [...plan].reverse()) {
  const li = document.createElement('li');
  li.textContent = s.part;
  li.dataset.step = s.step;
  $('order').appendChild(li);
}

// One label per part: "step  name", or the name and "stays" / "fixed" for parts the plan keeps.
const labels = parts.map((p) => {
  const div = document.createElement('div');
  div.className = 'tag' + (p.step ? '' : ' stays');
  div.textContent = p.step ? `${p.step}  ${p.part}` : `${p.part} (${p.fixed ? 'fixed' : 'stays'})`;
  $('tags').appendChild(div);
  const line = document.createElementNS('http://www.w3.org/2000/svg', 'line');
  $('leaders').appendChild(line);
  return { div, line, part: p };
});

let time = 0;
let playing = false;
let mixer = null;
let action = null;
let refit = () => {};
let captionText = '';

// Poses the scene at `t`: a finished LoopOnce action pauses itself, so it is woken each time.
function pose(t) {
  if (!mixer) return;
  action.paused = false;
  action.enabled = true;
  mixer.setTime(t);
}

function show(t) {
  time = Math.max(0, Math.min(t, end));
  const done = Math.min(plan.length, Math.floor(time / perStep + 1e-9));
  const current = done > 0 ? plan[done - 1] : null;
  $('step').textContent = `${done} / ${plan.length}`;
  $('part').textContent = current ? current.part : '(assembled)';
  $('tool').textContent = current ? current.tool : '-';
  $('direction').textContent = current ? current.direction : '-';
  captionText = current ? `step ${done} of ${plan.length}: ${current.part} along ${current.direction}`
                        : `assembled (${plan.length} steps to take it apart)`;
  $('caption').textContent = captionText;
  $('slider').value = String(time / perStep);
  for (const li of $('order').children) li.classList.toggle('gone', Number(li.dataset.step) <= done);
  document.body.dataset.step = String(done);
  pose(time);
  refit();
}

$('slider').max = String(plan.length);
$('slider').addEventListener('input', (e) => { playing = false; $('play').textContent = 'play'; show(Number(e.target.value) * perStep); });
$('play').addEventListener('click', () => {
  playing = !playing;
  if (playing && time >= end) show(0);
  $('play').textContent = playing ? 'pause' : 'play';
});
show((Number(query.get('step')) || 0) * perStep);

let renderer;
try {
  renderer = new THREE.WebGLRenderer({ canvas: $('view'), antialias: true, preserveDrawingBuffer: true });
} catch (e) {
  $('message').textContent = `No 3D view: WebGL is not available here (${e.message}).`;
}
if (renderer) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 2.5));
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(1, 3, 2);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(30, 1, 1e-4, 1e4);
  camera.up.set(0, 1, 0);  // glTF is +Y up (the scene's root turns the assembly's +Z to +Y)
  // A 2D assembly is seen from above (its +Y up on screen). A 3D one from the side, from above,
  // out of the 8 x 3 directions between the axes the one that looks most across the directions
  // the parts leave along, so that the explosion spreads on screen instead of along the line of
  // sight. (The plan's directions are in the assembly's frame: (x, y, z) is (x, z, -y) here.)
  const flat = extras.dimension === 2;
  const leaving = plan.map((s) => {
    const m = /\(([^,]+), ([^,]+), ([^)]+)\)/.exec(s.direction || '');
    const v = m ? new THREE.Vector3(Number(m[1]), Number(m[3]), -Number(m[2])) : new THREE.Vector3();
    return v.lengthSq() > 0 && v.x === v.x ? v.normalize() : null;
  }).filter(Boolean);
  let viewDirection = new THREE.Vector3(0.55, 0.5, 0.85).normalize();
  if (flat) {
    viewDirection = new THREE.Vector3(0, 1, 0);
    camera.up.set(0, 0, -1);
  } else if (leaving.length) {
    let best = -1;
    for (const sx of [-1, 1]) for (const sz of [-1, 1]) for (const [a, b, c] of [[0.55, 0.5, 0.85], [0.85, 0.5, 0.55], [0.7, 0.35, 0.7]]) {
      const v = new THREE.Vector3(sx * a, b, sz * c).normalize();
      const score = Math.min(...leaving.map((d) => 1 - Math.abs(v.dot(d))));
      if (score > best + 1e-9) { best = score; viewDirection = v; }
    }
  }
  const controls = new OrbitControls(camera, renderer.domElement);
  let userMoved = false;
  controls.addEventListener('start', () => { userMoved = true; });
  let nodes = [];
  // three.js's glTF loader sanitises node names (spaces become _, ':' and '.' go: "M2x10 screw:11-1"
  // is "M2x10_screw11-1"); the name as written, the part's, is in userData.name.
  const partName = (n) => n.userData.name ?? n.name;
  // The free area: right of the panel when it shows.
  const area = () => {
    const w = window.innerWidth, h = window.innerHeight;
    const panel = figure ? null : $('panel').getBoundingClientRect();
    const left = panel && panel.right < w * 0.5 ? panel.right + 8 : 0;
    return { left, top: 0, width: w - left, height: h - (figure ? 40 : 0) };
  };
  const resize = () => {
    const w = window.innerWidth, h = window.innerHeight;
    renderer.setSize(w, h, false);
    const a = area();
    camera.aspect = a.width / a.height;
    // The picture is drawn in the free area only.
    renderer.setViewport(a.left, h - a.top - a.height, a.width, a.height);
    renderer.setScissor(a.left, h - a.top - a.height, a.width, a.height);
    camera.updateProjectionMatrix();
    refit();
  };
  // Fits the camera to what is in view now: the assembled product at step 0, the product and the
  // parts taken out so far later on. The labels get a margin.
  // The steps done at the current time, and each node's removal step (0: stays).
  const stepsDone = () => Math.min(plan.length, Math.floor(time / perStep + 1e-9));
  const stepOf = (n) => { const p = parts.find((q) => q.part === partName(n)); return p ? p.step : 0; };
  // The product at this step: the parts still in it, and those leaving at this very step.
  const productNodes = () => { const done = stepsDone(); return nodes.filter((n) => !stepOf(n) || stepOf(n) >= done); };
  // Frames the product and the parts already out, as long as the product (on its base) keeps at
  // least half of the frame (issue 35); otherwise the parts out longest (the farthest: each stack's first) are
  // let go off the frame's edge, one by one, until it does.
  const fit = () => {
    if (!nodes.length) return;
    const product = productNodes();
    const out = nodes.filter((n) => !product.includes(n)).sort((a, b) => stepOf(a) - stepOf(b));
    let framed = nodes;
    if (query.get('frame') === 'all') { fitTo(nodes); return; }  // an overview: every part in view
    // Without a base (every part is taken off: nothing stays) there is no product to keep large,
    // and at the last steps it would be a part or two: every part in view, as taken apart.
    if (!product.some((n) => !stepOf(n))) { fitTo(nodes); return; }
    for (let drop = 0; ; ++drop) {
      framed = product.concat(out.slice(drop));
      fitTo(framed);
      if (drop >= out.length || !product.length || shareOf(product) >= 0.5) break;
    }
  };
  // The corners of each object's own box: far tighter on screen than the corners of their union's
  // box when parts lie out along diagonals.
  const cornersOf = (objects) => {
    const out = [];
    for (const n of objects) {
      const b = new THREE.Box3().setFromObject(n);
      if (b.isEmpty()) continue;
      for (const x of [b.min.x, b.max.x]) for (const y of [b.min.y, b.max.y]) for (const z of [b.min.z, b.max.z])
        out.push(new THREE.Vector3(x, y, z));
    }
    return out;
  };
  // The share of the free area `objects` span on screen: the larger of width and height.
  const shareOf = (objects) => {
    const corners = cornersOf(objects).map((c) => c.project(camera));
    if (!corners.length) return 0;
    const xs = corners.map((p) => p.x), ys = corners.map((p) => p.y);
    return Math.max((Math.max(...xs) - Math.min(...xs)) / 2, (Math.max(...ys) - Math.min(...ys)) / 2);
  };
  const place = (centre, distance) => {
    camera.position.copy(centre).addScaledVector(viewDirection, distance);
    camera.near = distance / 100;
    camera.far = distance * 100;
    camera.updateProjectionMatrix();
    camera.lookAt(centre);
    camera.updateMatrixWorld(true);
  };
  const fitTo = (objects) => {
    const corners = cornersOf(objects);
    if (!corners.length) return;
    const box = new THREE.Box3().setFromPoints(corners);
    const centre = box.getCenter(new THREE.Vector3());
    const radius = box.getSize(new THREE.Vector3()).length() / 2 || 1;
    const vertical = THREE.MathUtils.degToRad(camera.fov) / 2;
    const horizontal = Math.atan(Math.tan(vertical) * camera.aspect);
    let distance = (radius / Math.sin(Math.min(vertical, horizontal))) * 1.08;  // the bounding sphere fits
    // Then closer and centred, until the corners fill 85 % of the frame (the labels need the rest).
    // Assembled, the labels stand in columns left and right of the product: it keeps to the
    // middle of the width, leaving each column about a fifth of it.
    const across = assembled() ? Math.min(0.85, Math.max(0.45, 1 - 2 * (widestLabel() + 40) / area().width)) : 0.85;
    for (let pass = 0; pass < 6; ++pass) {
      place(centre, distance);
      const ps = corners.map((c) => c.clone().project(camera));
      const xs = ps.map((p) => p.x * 0.85 / across), ys = ps.map((p) => p.y);
      const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
      if (!(x1 > x0 || y1 > y0)) break;
      // Centre what is seen: move the target by the middle of the projected extents.
      const halfHeight = distance * Math.tan(vertical), halfWidth = halfHeight * camera.aspect;
      const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
      const up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
      centre.addScaledVector(right, ((x0 + x1) / 2) * halfWidth * across / 0.85).addScaledVector(up, ((y0 + y1) / 2) * halfHeight);
      const reach = Math.max((x1 - x0) / 2, (y1 - y0) / 2);
      distance *= 0.5 + 0.5 * reach / 0.85;
    }
    place(centre, distance);
    controls.target.copy(centre);
    controls.update();
  };
  refit = () => { if (!userMoved) fit(); };
  window.addEventListener('resize', resize);
  // Nothing taken out yet: the product as it is assembled.
  const assembled = () => time < 1e-9;
  const widestLabel = () => Math.max(0, ...labels.map((l) => l.div.offsetWidth));
  // A rectangle on screen (pixels) around what `objects` project to.
  const screenBox = (objects) => {
    const a = area();
    const box = new THREE.Box3();
    for (const n of objects) box.expandByObject(n);
    if (box.isEmpty()) return null;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const x of [box.min.x, box.max.x]) for (const y of [box.min.y, box.max.y]) for (const z of [box.min.z, box.max.z]) {
      const p = new THREE.Vector3(x, y, z).project(camera);
      const px = a.left + (p.x + 1) / 2 * a.width, py = a.top + (1 - p.y) / 2 * a.height;
      x0 = Math.min(x0, px); x1 = Math.max(x1, px); y0 = Math.min(y0, py); y1 = Math.max(y1, py);
    }
    return { x0, y0, x1, y1 };
  };
  const anchorOf = (l) => {
    const a = area();
    const node = nodes.find((n) => partName(n) === l.part.part);
    if (!node) return null;
    const c = new THREE.Box3().setFromObject(node).getCenter(new THREE.Vector3()).project(camera);
    return { x: a.left + (c.x + 1) / 2 * a.width, y: a.top + (1 - c.y) / 2 * a.height };
  };
  const drawLabel = (l, anchor, lx, ly) => {
    const w = l.div.offsetWidth, h = l.div.offsetHeight;
    l.div.style.left = `${lx}px`;
    l.div.style.top = `${ly}px`;
    const ax = anchor.x > lx + w / 2 ? lx + w : lx, ay = ly + h / 2;
    l.line.setAttribute('x1', anchor.x); l.line.setAttribute('y1', anchor.y);
    l.line.setAttribute('x2', ax); l.line.setAttribute('y2', ay);
  };
  // Assembled: callouts in two columns beside the product (the parts' centres all lie on it),
  // each label on the side of its part, in the order of the parts from top to bottom, so that
  // no label covers the product and leader lines do not cross within a column.
  const placeColumns = (product) => {
    const a = area();
    const mid = (product.x0 + product.x1) / 2;
    const items = labels.map((l) => ({ l, anchor: anchorOf(l) })).filter((i) => i.anchor);
    const left = items.filter((i) => i.anchor.x < mid), right = items.filter((i) => i.anchor.x >= mid);
    // Balanced: the labels nearest the middle change sides until neither has more than half + 1.
    const byMiddle = (i) => Math.abs(i.anchor.x - mid);
    while (left.length > right.length + 2) { left.sort((p, q) => byMiddle(q) - byMiddle(p)); right.push(left.pop()); }
    while (right.length > left.length + 2) { right.sort((p, q) => byMiddle(q) - byMiddle(p)); left.push(right.pop()); }
    for (const [column, onLeft] of [[left, true], [right, false]]) {
      column.sort((p, q) => p.anchor.y - q.anchor.y);
      const gap = 4, top = a.top + 4, bottom = a.top + a.height - 4;
      const ys = [];
      let y = top;
      for (const i of column) {  // downwards from each part's height, never overlapping
        const h = i.l.div.offsetHeight;
        y = Math.max(y, i.anchor.y - h / 2);
        ys.push(y);
        y += h + gap;
      }
      let limit = bottom;
      for (let k = column.length - 1; k >= 0; --k) {  // then up from the bottom where they ran out
        const h = column[k].l.div.offsetHeight;
        ys[k] = Math.max(top, Math.min(ys[k], limit - h));
        limit = ys[k] - gap;
      }
      column.forEach((i, k) => {
        const w = i.l.div.offsetWidth;
        const lx = onLeft ? Math.max(a.left + 4, product.x0 - 24 - w) : Math.min(a.left + a.width - w - 4, product.x1 + 24);
        drawLabel(i.l, i.anchor, lx, ys[k]);
      });
    }
  };
  // Labels: assembled, in columns beside the product; exploded, each at its part's centre on
  // screen, pushed outwards from the picture's centre, kept inside the free area; a leader line
  // joins label and part. The page records how many are inside the frame and how many cover the
  // product at step 0 (for the tests and for people).
  const placeLabels = () => {
    const a = area();
    const cx = a.left + a.width / 2, cy = a.top + a.height / 2;
    let inside = 0, overProduct = 0, offFrame = 0;
    const placed = [];
    const product = assembled() ? screenBox(nodes) : null;
    if (product) placeColumns(product);
    for (const l of labels) {
      if (product) {
        const r = l.div.getBoundingClientRect();
        if (r.left >= 0 && r.top >= 0 && r.right <= window.innerWidth && r.bottom <= window.innerHeight) inside++;
        if (r.left < product.x1 && product.x0 < r.right && r.top < product.y1 && product.y0 < r.bottom) overProduct++;
        continue;
      }
      const node = nodes.find((n) => partName(n) === l.part.part);
      if (!node) continue;
      const c = new THREE.Box3().setFromObject(node).getCenter(new THREE.Vector3()).project(camera);
      const px = a.left + (c.x + 1) / 2 * a.width, py = a.top + (1 - c.y) / 2 * a.height;
      // A part let go off the frame (fit keeps the product large): no label pinned to the edge.
      const beyond = px < a.left || px > a.left + a.width || py < a.top || py > a.top + a.height;
      l.div.style.display = beyond ? 'none' : '';
      l.line.style.display = beyond ? 'none' : '';
      if (beyond) { ++offFrame; continue; }
      let dx = px - cx, dy = py - cy;
      const len = Math.hypot(dx, dy) || 1;
      dx /= len; dy /= len;
      const w = l.div.offsetWidth, h = l.div.offsetHeight;
      let lx = px + dx * 36 - (dx < 0 ? w : 0), ly = py + dy * 28 - h / 2;
      lx = Math.max(a.left + 4, Math.min(lx, a.left + a.width - w - 4));
      ly = Math.max(a.top + 4, Math.min(ly, a.top + a.height - h - 4));
      // Away from labels already placed: down (or up at the bottom) until it is free.
      for (let tries = 0; tries < 40; ++tries) {
        const hit = placed.find((r) => lx < r.x + r.w + 2 && r.x < lx + w + 2 && ly < r.y + r.h + 1 && r.y < ly + h + 1);
        if (!hit) break;
        ly = dy >= 0 ? hit.y + hit.h + 2 : hit.y - h - 2;
        if (ly + h > a.top + a.height - 4 || ly < a.top + 4) { ly = Math.max(a.top + 4, Math.min(ly, a.top + a.height - h - 4)); lx += (dx < 0 ? -1 : 1) * (w / 2); }
        lx = Math.max(a.left + 4, Math.min(lx, a.left + a.width - w - 4));
      }
      placed.push({ x: lx, y: ly, w, h });
      drawLabel(l, { x: px, y: py }, lx, ly);
      if (lx >= 0 && ly >= 0 && lx + w <= window.innerWidth && ly + h <= window.innerHeight) inside++;
    }
    document.body.dataset.labelsInside = String(inside);
    document.body.dataset.beyondFrame = String(offFrame);
    const note = offFrame ? ` (${offFrame} part${offFrame === 1 ? '' : 's'} taken out earlier beyond the frame)` : '';
    $('caption').textContent = captionText + note;
    document.body.dataset.labelsOverProduct = String(overProduct);
    document.body.dataset.labels = String(labels.length);
  };
  // The share of the free area the whole scene covers on screen, and the product at this step
  // (for the tests and for people).
  const productShare = () => shareOf(nodes);
  new GLTFLoader().parse(JSON.stringify(data.gltf), '', (gltf) => {
    scene.add(gltf.scene);
    const byName = new Map();  // first in traversal order, as getObjectByName
    gltf.scene.traverse((o) => { if (!byName.has(partName(o))) byName.set(partName(o), o); });
    nodes = parts.map((p) => byName.get(p.part)).filter(Boolean);
    for (const n of nodes) {
      const p = parts.find((q) => q.part === partName(n));
      if (p && !p.step) n.traverse((o) => { if (o.material) { o.material = o.material.clone(); o.material.color.set(0xb8b8b8); } });
    }
    if (gltf.animations.length) {
      mixer = new THREE.AnimationMixer(gltf.scene);
      action = mixer.clipAction(gltf.animations[0]);
      action.setLoop(THREE.LoopOnce, 1);
      action.clampWhenFinished = true;
      action.play();
    }
    pose(time);
    gltf.scene.updateMatrixWorld(true);
    resize();
    fit();
    renderer.render(scene, camera);
    placeLabels();
    document.body.dataset.productShare = productShare().toFixed(3);
    document.body.dataset.productAtStepShare = shareOf(productNodes()).toFixed(3);
    // `?shares=1`: the product's share at every step, framed as each step is (for the tests).
    if (query.get('shares')) {
      const at = time, shares = [];
      for (let k = 0; k <= plan.length; ++k) {
        show(k * perStep);
        gltf.scene.updateMatrixWorld(true);
        shares.push(shareOf(productNodes()).toFixed(3));
      }
      show(at);
      document.body.dataset.productSharesByStep = shares.join(' ');
    }
    document.body.dataset.loaded = 'yes';
  }, (error) => { $('message').textContent = `Cannot read the scene: ${error.message || error}`; });
  renderer.setScissorTest(true);
  const clock = new THREE.Clock();
  renderer.setAnimationLoop(() => {
    const dt = clock.getDelta();
    if (playing) {
      show(time + dt);
      if (time >= end) { playing = false; $('play').textContent = 'play'; }
    }
    controls.update();
    renderer.render(scene, camera);
    placeLabels();
  });
}
