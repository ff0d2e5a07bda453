// spacearm's animation page: reads the scene JSON inlined by the Rust crate
// spacearm-viewer (element #spacearm-scene) and animates it with three.js.
// World frame z up. The scene has figures (robots and rigid bodies: their
// frames, visuals, boxes, stick figure) and panels (one per trajectory,
// side by side or overlaid), each with actors: a figure and, per sample,
// the world pose [x, y, z, qx, qy, qz, qw] of each of its frames, already
// computed (forward kinematics) on the Rust side.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildUi } from './ui.js';
import { decodeF32, decodeU32, sampleAt } from './data.js';

const PALETTE = [0x4f9dff, 0xff9f43, 0x2ecc71, 0xe84393, 0xf1c40f, 0x9b59b6];

function shapeGeometry(shape, meshes) {
  switch (shape.kind) {
    case 'box':
      return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, 24, 16);
    case 'cylinder': {
      // three's cylinders run along y, URDF's along z.
      const g = new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 32);
      g.rotateX(Math.PI / 2);
      return g;
    }
    case 'mesh':
      return meshes[shape.mesh];
    default:
      return null;
  }
}

function placed(obj, p) {
  obj.position.set(p.position[0], p.position[1], p.position[2]);
  obj.quaternion.set(p.quaternion[0], p.quaternion[1], p.quaternion[2], p.quaternion[3]);
  return obj;
}

// The drawn objects of one actor (a figure moving along its samples) in
// its panel's group.
function buildActor(scene, meshes, panel, a, ri) {
  const fig = scene.figures[a.figure];
  const nframes = fig.frames.length;
  const actor = {
    label: a.label,
    fig,
    nframes,
    n: a.samples,
    time: decodeF32(a.time),
    poses: decodeF32(a.poses),
    rpy: a.rpy ? decodeF32(a.rpy) : null,
    deflection: a.deflection ? decodeF32(a.deflection) : null,
    index: 0,
  };
  const group = panel.group;
  const tint = new THREE.Color(panel.color);
  const overlayGhost = scene.layout === 'overlay' && ri > 0;
  const material = (rgba) => {
    const c = rgba ? new THREE.Color(rgba[0], rgba[1], rgba[2]) : new THREE.Color(0xb8c0cc);
    if (scene.layout === 'overlay') c.lerp(tint, 0.45);
    return new THREE.MeshStandardMaterial({
      color: c, metalness: 0.15, roughness: 0.6, flatShading: true,
      transparent: overlayGhost, opacity: overlayGhost ? 0.55 : 1,
      side: THREE.DoubleSide,
    });
  };
  actor.frameObjs = [];
  for (let f = 0; f < nframes; f++) {
    const o = new THREE.Object3D();
    o.name = fig.frames[f];
    group.add(o);
    actor.frameObjs.push(o);
  }
  actor.meshCount = 0;
  for (const v of fig.visuals) {
    const g = shapeGeometry(v.shape, meshes);
    if (!g) continue;
    const m = placed(new THREE.Mesh(g, material(v.color)), v);
    m.scale.set(v.scale[0], v.scale[1], v.scale[2]);
    if (v.shape.kind === 'mesh') actor.meshCount++;
    actor.frameObjs[v.frame].add(m);
  }
  const boxMat = new THREE.MeshStandardMaterial({ color: tint, transparent: true, opacity: 0.45, roughness: 0.8 });
  for (const b of fig.boxes) {
    const m = placed(new THREE.Mesh(new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]), boxMat), b);
    actor.frameObjs[b.frame].add(m);
  }
  // Base frame axes (a body's own frame).
  actor.baseAxes = new THREE.AxesHelper(1);
  actor.frameObjs[fig.baseFrame].add(actor.baseAxes);
  // End-effector trail.
  if (fig.eeFrame !== null && fig.eeFrame !== undefined) {
    const trail = new Float32Array(actor.n * 3);
    for (let k = 0; k < actor.n; k++) {
      const o = (k * nframes + fig.eeFrame) * 7;
      trail.set(actor.poses.subarray(o, o + 3), k * 3);
    }
    const tg = new THREE.BufferGeometry();
    tg.setAttribute('position', new THREE.BufferAttribute(trail, 3));
    actor.trail = new THREE.Line(tg, new THREE.LineBasicMaterial({ color: panel.color }));
    actor.trail.frustumCulled = false;
    group.add(actor.trail);
  }
  // Stick-and-joint figure.
  const sg = new THREE.BufferGeometry();
  sg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(fig.sticks.length * 6), 3));
  actor.sticks = new THREE.LineSegments(sg, new THREE.LineBasicMaterial({ color: 0xffe066 }));
  actor.sticks.frustumCulled = false;
  actor.joints = fig.sticks.map(() => {
    const s = new THREE.Mesh(new THREE.SphereGeometry(1, 12, 8), new THREE.MeshStandardMaterial({ color: 0xffe066 }));
    group.add(s);
    return s;
  });
  group.add(actor.sticks);
  // A flexible base: the spring's rest frame (ghost axes) and a line from
  // its origin to the base origin.
  if (a.rest) {
    actor.rest = placed(new THREE.AxesHelper(1), a.rest);
    actor.rest.material.transparent = true;
    actor.rest.material.opacity = 0.4;
    group.add(actor.rest);
    const lg = new THREE.BufferGeometry();
    lg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6), 3));
    actor.spring = new THREE.Line(lg, new THREE.LineBasicMaterial({ color: 0xff6b6b }));
    actor.spring.frustumCulled = false;
    group.add(actor.spring);
  }
  return actor;
}

function applyActor(actor, t) {
  const width = actor.nframes * 7;
  const { values, index } = sampleAt(actor.time, actor.poses, width, t);
  for (let f = 0; f < actor.nframes; f++) {
    const o = f * 7;
    const obj = actor.frameObjs[f];
    obj.position.set(values[o], values[o + 1], values[o + 2]);
    obj.quaternion.set(values[o + 3], values[o + 4], values[o + 5], values[o + 6]).normalize();
  }
  if (actor.trail) actor.trail.geometry.setDrawRange(0, index + 1);
  const sp = actor.sticks.geometry.attributes.position;
  actor.fig.sticks.forEach(([a, b], k) => {
    sp.setXYZ(2 * k, values[a * 7], values[a * 7 + 1], values[a * 7 + 2]);
    sp.setXYZ(2 * k + 1, values[b * 7], values[b * 7 + 1], values[b * 7 + 2]);
    actor.joints[k].position.set(values[b * 7], values[b * 7 + 1], values[b * 7 + 2]);
  });
  sp.needsUpdate = true;
  if (actor.spring) {
    const p = actor.spring.geometry.attributes.position;
    const r = actor.rest.position;
    const b = actor.fig.baseFrame * 7;
    p.setXYZ(0, r.x, r.y, r.z);
    p.setXYZ(1, values[b], values[b + 1], values[b + 2]);
    p.needsUpdate = true;
  }
  actor.index = index;
}

function main() {
  const scene = JSON.parse(document.getElementById('spacearm-scene').textContent);

  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  document.body.appendChild(renderer.domElement);

  const world = new THREE.Scene();
  world.background = new THREE.Color(0x10141c);
  world.add(new THREE.HemisphereLight(0xffffff, 0x303040, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2.0);
  sun.position.set(3, -4, 6);
  world.add(sun);

  const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.01, 1000);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;

  // Shared mesh geometries, de-duplicated on the Rust side.
  let meshVertexCount = 0;
  const meshes = scene.meshes.map((m) => {
    const g = new THREE.BufferGeometry();
    const pos = decodeF32(m.positions);
    meshVertexCount += pos.length / 3;
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    g.setIndex(new THREE.BufferAttribute(decodeU32(m.indices), 1));
    g.computeVertexNormals();
    g.computeBoundingSphere();
    return g;
  });

  const panels = scene.panels.map((p, ri) => {
    const panel = { label: p.label, color: PALETTE[ri % PALETTE.length], group: new THREE.Group() };
    world.add(panel.group);
    panel.actors = p.actors.map((a) => buildActor(scene, meshes, panel, a, ri));
    // The readout follows the panel's first robot.
    panel.main = panel.actors.find((a) => a.rpy) || panel.actors[0];
    return panel;
  });
  const actors = panels.flatMap((p) => p.actors);

  let sticksVisible = scene.figures.some((f) => f.showSticks);

  const t0 = Math.min(...actors.map((a) => a.time[0]));
  const t1 = Math.max(...actors.map((a) => a.time[a.n - 1]));
  const state = { t: t0, playing: true, speed: 1 };

  function applyTime(t) {
    state.t = Math.min(Math.max(t, t0), t1);
    for (const a of actors) applyActor(a, state.t);
  }

  function setSticks(on) {
    sticksVisible = on;
    for (const a of actors) {
      a.sticks.visible = on;
      a.joints.forEach((j) => { j.visible = on; });
    }
  }

  // Layout: size from the first sample, then side by side along world y.
  applyTime(t0);
  const box0 = new THREE.Box3();
  for (const p of panels) box0.expandByObject(p.group);
  const size = box0.getSize(new THREE.Vector3());
  const extent = Math.max(size.x, size.y, size.z, 0.2);
  for (const a of actors) {
    a.baseAxes.scale.setScalar((a.fig.robot ? 0.25 : 0.15) * extent);
    if (a.rest) a.rest.scale.setScalar(0.3 * extent);
    a.joints.forEach((j) => j.scale.setScalar(0.02 * extent));
  }
  if (scene.layout !== 'overlay') {
    const spacing = Math.max(size.y, 0.5 * extent) * 1.35;
    panels.forEach((p, ri) => { p.group.position.y = (ri - (panels.length - 1) / 2) * spacing; });
  }
  const worldAxes = new THREE.AxesHelper(0.5 * extent);
  world.add(worldAxes);
  const grid = new THREE.GridHelper(4 * extent * Math.max(1, panels.length), 20, 0x3a4658, 0x232b38);
  grid.rotateX(Math.PI / 2);
  grid.position.z = box0.min.z - 0.05 * extent;
  world.add(grid);
  setSticks(sticksVisible);

  function resetView() {
    const all = new THREE.Box3();
    for (const p of panels) all.expandByObject(p.group);
    const c = all.getCenter(new THREE.Vector3());
    const r = Math.max(all.getSize(new THREE.Vector3()).length() / 2, 0.1);
    const dist = r / Math.sin((camera.fov * Math.PI) / 360) * 0.8;
    const dir = new THREE.Vector3(1.0, -0.25, 0.45).normalize();
    camera.position.copy(c).addScaledVector(dir, dist);
    camera.near = dist / 100;
    camera.far = dist * 100;
    camera.updateProjectionMatrix();
    controls.target.copy(c);
    controls.update();
  }
  resetView();

  const ui = buildUi({
    scene, panels, t0, t1, state,
    onSeek: (t) => { applyTime(t); },
    onReset: resetView,
    onSticks: setSticks,
    sticksVisible,
  });

  const labelPos = new THREE.Vector3();
  function render() {
    renderer.render(world, camera);
    for (const p of panels) {
      const b = new THREE.Box3().setFromObject(p.group);
      labelPos.set((b.min.x + b.max.x) / 2, (b.min.y + b.max.y) / 2, b.max.z).project(camera);
      ui.placeLabel(p, (labelPos.x * 0.5 + 0.5) * window.innerWidth, (-labelPos.y * 0.5 + 0.5) * window.innerHeight);
    }
    ui.update();
  }

  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  let last = performance.now();
  function tick(now) {
    const dt = Math.min((now - last) / 1000, 0.1);
    last = now;
    if (state.playing && t1 > t0) {
      let t = state.t + dt * state.speed;
      if (t > t1) t = t0; // loop
      applyTime(t);
    }
    render();
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);

  // Handle for tests and for the console.
  const pos = new THREE.Vector3();
  const quat = new THREE.Quaternion();
  let hidden = null;
  window.spacearm = {
    get time() { return state.t; },
    duration: [t0, t1],
    warnings: scene.warnings,
    get sticksVisible() { return sticksVisible; },
    runs: panels.map((p) => p.label),
    actors: panels.map((p) => p.actors.map((a) => a.label)),
    // Vertices of the decoded meshes, and mesh objects drawn.
    meshVertexCount,
    meshObjects: actors.reduce((n, a) => n + a.meshCount, 0),
    // The drawn world pose of frame `frame` (name) of actor `actor` of
    // panel `panel` (indices), at the current time.
    framePose(panel, actor, frame) {
      const a = panels[panel].actors[actor];
      const o = a.frameObjs[a.fig.frames.indexOf(frame)];
      o.updateWorldMatrix(true, false);
      o.getWorldPosition(pos);
      o.getWorldQuaternion(quat);
      return { position: pos.toArray(), quaternion: quat.toArray() };
    },
    // Draws only the base body's shapes of panel `panel` at time t (null:
    // everything again), for pixel checks of the base alone.
    isolateBase(panel, t) {
      if (hidden) {
        for (const [o, v] of hidden) o.visible = v;
        hidden = null;
      }
      if (panel === null || panel === undefined) { render(); return; }
      hidden = [];
      const a = panels[panel].main;
      const keep = new Set(a.frameObjs[a.fig.baseFrame].children.filter((c) => c.isMesh));
      world.traverse((o) => {
        if ((o.isMesh || o.isLine || o.isPoints) && !keep.has(o)) {
          hidden.push([o, o.visible]);
          o.visible = false;
        }
      });
      this.seek(t);
    },
    pause() { state.playing = false; ui.update(); },
    play() { state.playing = true; ui.update(); },
    seek(t) { state.playing = false; applyTime(t); render(); },
    render,
    ready: true,
  };
}

try {
  main();
} catch (e) {
  console.error('spacearm viewer: ' + (e && e.stack ? e.stack : e));
}
