// apart's exploded-view page (written by `apart explode`): the plan's glTF scene with its
// animation, a step slider, play/pause, and the current step's part, tool and direction. The
// page carries its data (window.APART_EXPLODED) and this bundle inline, so it opens from disk
// with no server and no network. Without WebGL the controls and texts still work.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const data = window.APART_EXPLODED;
const extras = data.gltf.extras || {};
const plan = extras.plan || [];
const perStep = extras.seconds_per_step || 1;
const end = plan.length * perStep;
const $ = (id) => document.getElementById(id);

// The assembly order is the plan reversed.
for (const s of [...plan].reverse()) {
  const li = document.createElement('li');
  li.textContent = s.part;
  li.dataset.step = s.step;
  $('order').appendChild(li);
}

let time = 0;
let playing = false;
let mixer = null;
let action = null;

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
  $('slider').value = String(time / perStep);
  for (const li of $('order').children) li.classList.toggle('gone', Number(li.dataset.step) <= done);
  document.body.dataset.step = String(done);
  pose(time);
}

$('slider').max = String(plan.length);
$('slider').addEventListener('input', (e) => { playing = false; $('play').textContent = 'play'; show(Number(e.target.value) * perStep); });
$('play').addEventListener('click', () => {
  playing = !playing;
  if (playing && time >= end) show(0);
  $('play').textContent = playing ? 'pause' : 'play';
});
const query = new URLSearchParams(window.location.search);
show((Number(query.get('step')) || 0) * perStep);

let renderer;
try {
  renderer = new THREE.WebGLRenderer({ canvas: $('view'), antialias: true, preserveDrawingBuffer: true });
} catch (e) {
  $('message').textContent = `No 3D view: WebGL is not available here (${e.message}).`;
}
if (renderer) {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f4);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 2.5));
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(1, 2, 3);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 1, 1e-4, 1e4);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, renderer.domElement);
  const resize = () => {
    const w = window.innerWidth, h = window.innerHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  };
  window.addEventListener('resize', resize);
  resize();
  new GLTFLoader().parse(JSON.stringify(data.gltf), '', (gltf) => {
    scene.add(gltf.scene);
    if (gltf.animations.length) {
      mixer = new THREE.AnimationMixer(gltf.scene);
      action = mixer.clipAction(gltf.animations[0]);
      action.setLoop(THREE.LoopOnce, 1);
      action.clampWhenFinished = true;
      action.play();
    }
    // Frame the assembly and its exploded state together.
    const box = new THREE.Box3().setFromObject(gltf.scene);
    if (mixer) {
      pose(end);
      gltf.scene.updateMatrixWorld(true);
      box.union(new THREE.Box3().setFromObject(gltf.scene));
      pose(time);
    }
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length() || 1;
    camera.position.copy(centre).add(new THREE.Vector3(0.55, -0.85, 0.5).multiplyScalar(size * 1.05));
    controls.target.copy(centre);
    controls.update();
    document.body.dataset.loaded = 'yes';
  }, (error) => { $('message').textContent = `Cannot read the scene: ${error.message || error}`; });
  const clock = new THREE.Clock();
  renderer.setAnimationLoop(() => {
    const dt = clock.getDelta();
    if (playing) {
      show(time + dt);
      if (time >= end) { playing = false; $('play').textContent = 'play'; }
    }
    controls.update();
    renderer.render(scene, camera);
  });
}
