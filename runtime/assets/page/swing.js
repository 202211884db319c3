// The swing page: draws the scene of `swingsim` (embedded as JSON) with three.js in the
// ground frame N (X down-range, Z up, Y = Z × X toward the golfer), with playback controls
// and readouts. Everything it needs is in the page.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const scene = JSON.parse(document.getElementById('swing-scene').textContent);
const $ = (id) => document.getElementById(id);

// The swing ends at the impact (the model stops there); the ball flies on afterwards.
const start = Math.min(...scene.shafts.map((s) => s.t[0]));
const lastImpact = Math.max(...scene.shafts.map((s) => s.impact_time_s));
const end = Math.max(...scene.shafts.map((s) => s.impact_time_s + s.ball.flight_time_s));

const canvas = $('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
const world = new THREE.Scene();
world.background = new THREE.Color(scene.background);
const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 2000);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;

world.add(new THREE.HemisphereLight(0xffffff, 0x667766, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(-3, -4, 6);
world.add(sun);

// Ground, target line (+X through the ball) and ball start.
const ground = new THREE.Mesh(
  new THREE.PlaneGeometry(600, 120),
  new THREE.MeshLambertMaterial({ color: 0x9cc58a }),
);
ground.position.set(250, 0, scene.ground_z - 0.002);
world.add(ground);
const grid = new THREE.GridHelper(10, 20, 0x6f9a60, 0x86b276);
grid.rotation.x = Math.PI / 2;
grid.position.z = scene.ground_z - 0.001;
world.add(grid);
const ballStart = scene.shafts[0].ball.start;
const targetLine = new THREE.Line(
  new THREE.BufferGeometry().setFromPoints([
    new THREE.Vector3(ballStart[0] - 3, ballStart[1], scene.ground_z),
    new THREE.Vector3(ballStart[0] + 300, ballStart[1], scene.ground_z),
  ]),
  new THREE.LineBasicMaterial({ color: 0xffffff }),
);
world.add(targetLine);

const Y = new THREE.Vector3(0, 1, 0);
const v3 = (a, i = 0) => new THREE.Vector3(a[i], a[i + 1], a[i + 2]);

// A limb: a cylinder of unit height along Y, placed between two points each frame.
function limb(radius, material) {
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, 1, 16), material);
  return {
    mesh,
    between(a, b) {
      const d = new THREE.Vector3().subVectors(b, a);
      mesh.position.copy(a).addScaledVector(d, 0.5);
      mesh.quaternion.setFromUnitVectors(Y, d.clone().normalize());
      mesh.scale.set(1, d.length(), 1);
    },
  };
}

// One shaft's golfer, club and ball.
function figure(shaft) {
  const colour = new THREE.Color(shaft.colour);
  const body = new THREE.MeshLambertMaterial({ color: 0xc8b49a });
  const club = new THREE.MeshLambertMaterial({ color: colour });
  const group = new THREE.Group();
  const limbs = [limb(0.045, body), limb(0.03, body), limb(0.02, body)];
  const joints = scene.joints.map(() => new THREE.Mesh(new THREE.SphereGeometry(0.04, 16, 12), body));
  const grip = new THREE.Mesh(new THREE.SphereGeometry(0.025, 12, 10), body);
  limbs.forEach((l) => group.add(l.mesh));
  joints.forEach((j) => group.add(j));
  group.add(grip);
  const shaftMesh = new THREE.Mesh(new THREE.BufferGeometry(), club);
  group.add(shaftMesh);
  // Clubhead: a box in the tip section frame (e1 along the shaft, e2 toward the toe, e3
  // behind the face), the face a plate on its normal, and the normal as an arrow.
  const head = new THREE.Mesh(
    new THREE.BoxGeometry(0.05, 0.11, 0.09),
    new THREE.MeshLambertMaterial({ color: 0x333333 }),
  );
  group.add(head);
  const face = new THREE.Mesh(
    new THREE.PlaneGeometry(0.1, 0.05),
    new THREE.MeshLambertMaterial({ color: colour, side: THREE.DoubleSide }),
  );
  group.add(face);
  const normal = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.15, colour, 0.03, 0.015);
  group.add(normal);
  const ball = new THREE.Mesh(
    new THREE.SphereGeometry(scene.ball_radius_m, 20, 14),
    new THREE.MeshLambertMaterial({ color: 0xffffff }),
  );
  group.add(ball);
  const flight = shaft.ball.flight;
  const path = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: colour }));
  group.add(path);
  world.add(group);

  const J = scene.joints.length;
  const S = shaft.stations;
  const basis = new THREE.Matrix4();

  // The frame at time t: linear between samples; the impact pose after the impact.
  function sample(t) {
    const times = shaft.t;
    if (t <= times[0]) return [0, 0, 0];
    if (t >= times[times.length - 1]) return [times.length - 1, times.length - 1, 0];
    let lo = 0;
    let hi = times.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid;
      else hi = mid;
    }
    return [lo, hi, (t - times[lo]) / (times[hi] - times[lo])];
  }
  const lerp = (rows, [i, j, w], k) => rows[i][k] + w * (rows[j][k] - rows[i][k]);
  const point = (rows, s, k) => new THREE.Vector3(lerp(rows, s, k), lerp(rows, s, k + 1), lerp(rows, s, k + 2));

  return {
    group,
    show(t, bend) {
      const s = sample(t);
      const centres = [];
      for (let j = 0; j < J; j++) centres.push(point(shaft.joints, s, 3 * j));
      // Each station bent `bend` times as far from its undeformed place.
      const stations = [];
      for (let k = 0; k < S; k++) {
        const straight = point(shaft.undeformed, s, 3 * k);
        const bent = point(shaft.shaft, s, 3 * k);
        stations.push(straight.clone().addScaledVector(bent.sub(straight), bend));
      }
      const gripAt = stations[0];
      centres.forEach((c, j) => joints[j].position.copy(c));
      grip.position.copy(gripAt);
      const chain = [...centres, gripAt];
      limbs.forEach((l, k) => l.between(chain[k], chain[k + 1]));
      shaftMesh.geometry.dispose();
      shaftMesh.geometry = new THREE.TubeGeometry(new THREE.CatmullRomCurve3(stations), 48, 0.006, 8, false);
      // The head moves with the exaggerated tip.
      const tipShift = stations[S - 1].clone().sub(point(shaft.shaft, s, 3 * (S - 1)));
      const com = point(shaft.head, s, 0).add(tipShift);
      const e = [point(shaft.head, s, 3), point(shaft.head, s, 6), point(shaft.head, s, 9)];
      e.forEach((x) => x.normalize());
      basis.makeBasis(e[0], e[1], e[2]);
      head.position.copy(com);
      head.quaternion.setFromRotationMatrix(basis);
      const centre = point(shaft.head, s, 12).add(tipShift);
      const n = point(shaft.head, s, 15).normalize();
      const u = e[1].clone().addScaledVector(n, -e[1].dot(n)).normalize();
      basis.makeBasis(u, new THREE.Vector3().crossVectors(n, u), n);
      face.position.copy(centre).addScaledVector(n, 0.001);
      face.quaternion.setFromRotationMatrix(basis);
      normal.position.copy(centre);
      normal.setDirection(n);
      // The ball: at rest until the impact, then along its flight.
      const dt = t - shaft.impact_time_s;
      const at = v3(shaft.ball.start);
      let shown = 0;
      if (dt > 0) {
        while (shown + 1 < flight.length && flight[shown + 1][0] <= dt) shown++;
        const [t0, x0, y0, z0] = flight[shown];
        const next = flight[Math.min(shown + 1, flight.length - 1)];
        const w = next[0] > t0 ? Math.min(1, (dt - t0) / (next[0] - t0)) : 0;
        at.add(new THREE.Vector3(x0 + w * (next[1] - x0), y0 + w * (next[2] - y0), z0 + w * (next[3] - z0)));
      }
      ball.position.copy(at);
      const trail = dt > 0 ? flight.slice(0, shown + 1).map((p) => v3(shaft.ball.start).add(v3(p, 1))) : [];
      trail.push(at.clone());
      path.geometry.dispose();
      path.geometry = new THREE.BufferGeometry().setFromPoints(trail);
      return s;
    },
  };
}

const figures = scene.shafts.map(figure);

// Readouts: one row per shaft.
const digits = scene.readout_digits;
const fmt = (x, d) => (Object.is(x, -0) ? 0 : x).toFixed(d);
const tbody = $('readout-rows');
const head = $('readout-head');
for (const name of scene.generators) {
  const th = document.createElement('th');
  th.textContent = `${name} N·m`;
  head.appendChild(th);
}
const rows = scene.shafts.map((shaft) => {
  const tr = document.createElement('tr');
  tr.id = `readout-${shaft.name}`;
  const cells = {};
  const keys = ['name', 't', 'speed', 'tip', 'face', ...scene.generators.map((_, k) => `torque${k}`)];
  for (const key of keys) {
    const td = document.createElement('td');
    td.dataset.readout = key;
    cells[key] = td;
    tr.appendChild(td);
  }
  cells.name.textContent = shaft.name;
  cells.name.style.color = shaft.colour;
  tbody.appendChild(tr);
  return cells;
});

function readouts(t, k, s) {
  const cells = rows[k];
  // Readouts of the nearest sample, which at and after the impact is the impact's.
  const i = s[2] < 0.5 ? s[0] : s[1];
  const r = scene.shafts[k].readouts;
  cells.t.textContent = fmt(t, digits.t);
  cells.speed.textContent = fmt(r.speed_mps[i], digits.speed);
  cells.tip.textContent = fmt(1e3 * r.tip_deflection_m[i], digits.tip_mm);
  cells.face.textContent = fmt(r.face_angle_deg[i], digits.face);
  scene.generators.forEach((_, g) => {
    cells[`torque${g}`].textContent = fmt(r.torques_nm[i][g], digits.torque);
  });
}

// Legend with a toggle per shaft.
const legend = $('legend');
scene.shafts.forEach((shaft, k) => {
  const label = document.createElement('label');
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.checked = true;
  box.id = `toggle-${shaft.name}`;
  box.addEventListener('change', () => {
    figures[k].group.visible = box.checked;
    $(`readout-${shaft.name}`).hidden = !box.checked;
    draw();
  });
  const swatch = document.createElement('span');
  swatch.className = 'swatch';
  swatch.style.background = shaft.colour;
  label.append(box, swatch, shaft.name);
  legend.appendChild(label);
});

// Camera presets around the golfer: face-on looks from the ball's side (−Y), down the line
// from behind the golfer along the target line (−X), from above down Z.
const focus = new THREE.Vector3(...scene.focus);
const presets = {
  'face-on': [0, -6.5, 0.3],
  'down-the-line': [-6.5, -0.3, 0.6],
  above: [0.001, -0.4, 7],
};
function preset(name) {
  const [x, y, z] = presets[name];
  camera.position.set(focus.x + x, focus.y + y, focus.z + z);
  controls.target.copy(focus);
  controls.update();
  draw();
}
for (const name of Object.keys(presets)) {
  $(`camera-${name}`).addEventListener('click', () => preset(name));
}

// Time, playback and bend. The scrubber gives three quarters of its travel to the swing
// (about a quarter of a second) and the last quarter to the ball's flight (seconds).
const scrubber = $('scrubber');
const SWING_STEPS = 3000;
const STEPS = 4000;
scrubber.min = '0';
scrubber.max = String(STEPS);
scrubber.step = '1';
const impacts = scene.shafts.map((s) => s.impact_time_s);
// A step of the scrubber within half a step of a shaft's impact is that impact, so that
// every impact can be scrubbed to.
function toTime(v) {
  if (v > SWING_STEPS) return lastImpact + ((end - lastImpact) * (v - SWING_STEPS)) / (STEPS - SWING_STEPS);
  const t = start + ((lastImpact - start) * v) / SWING_STEPS;
  const half = (lastImpact - start) / SWING_STEPS / 2;
  return impacts.find((impact) => Math.abs(t - impact) <= half) ?? t;
}
function toValue(t) {
  if (t <= lastImpact) return Math.round((SWING_STEPS * (t - start)) / (lastImpact - start || 1));
  return SWING_STEPS + Math.round(((STEPS - SWING_STEPS) * (t - lastImpact)) / (end - lastImpact || 1));
}
scrubber.value = '0';
let time = start;
let playing = false;
let last = null;
const speed = () => Number(document.querySelector('input[name=speed]:checked').value);
const bend = () => Number($('bend').value);

function draw() {
  $('bend-label').textContent = `×${bend()}`;
  $('time-label').textContent = `${fmt(time, 3)} s`;
  figures.forEach((f, k) => {
    const s = f.show(time, bend());
    readouts(time, k, s);
  });
  renderer.render(world, camera);
}

function setTime(t) {
  time = Math.min(end, Math.max(start, t));
  scrubber.value = String(toValue(time));
  draw();
}

scrubber.addEventListener('input', () => {
  time = toTime(Number(scrubber.value));
  draw();
});
$('bend').addEventListener('input', draw);
$('play').addEventListener('click', () => {
  playing = !playing;
  $('play').textContent = playing ? 'Pause' : 'Play';
  if (playing && time >= end) setTime(start);
  last = null;
});
$('to-impact').addEventListener('click', () => setTime(lastImpact));
controls.addEventListener('change', () => renderer.render(world, camera));

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  draw();
}
window.addEventListener('resize', resize);

function frame(now) {
  if (playing) {
    if (last !== null) {
      const t = time + ((now - last) / 1000) * speed();
      setTime(t);
      if (t >= end) {
        playing = false;
        $('play').textContent = 'Play';
      }
    }
    last = now;
  }
  requestAnimationFrame(frame);
}

preset('face-on');
resize();
requestAnimationFrame(frame);

// For tests and scripts: the times and a way to project the model onto the canvas.
window.swingPage = {
  start,
  end,
  impacts,
  // The scrubber's position for time t.
  scrubberValue: toValue,
  setTime,
  preset,
  // The canvas box (pixels, origin top left) around the joints and shaft stations now shown.
  modelBox() {
    const box = { left: Infinity, top: Infinity, right: -Infinity, bottom: -Infinity };
    for (const f of figures) {
      f.group.traverse((o) => {
        if (!o.isMesh || o.geometry.type === 'SphereGeometry' && o.geometry.parameters.radius === scene.ball_radius_m) return;
        const p = o.getWorldPosition(new THREE.Vector3()).project(camera);
        const x = ((p.x + 1) / 2) * canvas.width;
        const y = ((1 - p.y) / 2) * canvas.height;
        box.left = Math.min(box.left, x);
        box.right = Math.max(box.right, x);
        box.top = Math.min(box.top, y);
        box.bottom = Math.max(box.bottom, y);
      });
    }
    return box;
  },
};
document.body.dataset.ready = 'true';
