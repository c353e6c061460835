// graspdb viewer: draws the scene that `graspdb view` embeds in the page (the JSON in
// <script id="graspdb-scene">; exchange/viewer_page.hpp documents its layout) with three.js.
// Metres, the object's frame, z up. Binary arrays are base64 of little-endian float32/uint32.
// window.graspdbViewer is the page's interface for scripts (`graspdb render`, the browser
// tests): ready, rowCount(), graspCount(), select(i), selected(), choices(), choose(),
// setPictureMode(on), objectColor.
(function () {
  'use strict';

  const colours = {
    object: 0xd9853b, hand: 0x6f8fb8, ghost: 0x9fb4d0, contact: 0xd62828,
    normal: 0x8b1010, cone: 0x2e9e4a, background: 0xffffff,
  };
  const scene_data = JSON.parse(document.getElementById('graspdb-scene').textContent);

  function bytes_of(base64) {
    const text = atob(base64);
    const out = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) out[i] = text.charCodeAt(i);
    return out;
  }
  function float32s(base64) {
    const bytes = bytes_of(base64);
    const view = new DataView(bytes.buffer);
    const out = new Float32Array(bytes.length / 4);
    for (let i = 0; i < out.length; ++i) out[i] = view.getFloat32(4 * i, true);
    return out;
  }
  function uint32s(base64) {
    const bytes = bytes_of(base64);
    const view = new DataView(bytes.buffer);
    const out = new Uint32Array(bytes.length / 4);
    for (let i = 0; i < out.length; ++i) out[i] = view.getUint32(4 * i, true);
    return out;
  }
  function number_text(x, digits) {
    return (x === null || !isFinite(x)) ? '\u2013' : Number(x).toPrecision(digits);
  }
  function element(tag, attributes, text) {
    const e = document.createElement(tag);
    for (const k in attributes || {}) e.setAttribute(k, attributes[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  // ---- geometry ------------------------------------------------------------------------------

  function object_geometry(model) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(float32s(model.vertices), 3));
    g.setIndex(new THREE.BufferAttribute(uint32s(model.triangles), 1));
    g.computeVertexNormals();
    g.computeBoundingSphere();
    return g;
  }

  // Unit directions spread over the sphere: a shape's core grown by its rounding is the hull of
  // the core's points each moved by rounding * d.
  const round_directions = (function () {
    const out = [];
    const rings = 6, steps = 12;
    out.push(new THREE.Vector3(0, 0, 1), new THREE.Vector3(0, 0, -1));
    for (let i = 1; i < rings; ++i) {
      const polar = Math.PI * i / rings;
      for (let j = 0; j < steps; ++j) {
        const azimuth = 2 * Math.PI * (j + 0.5 * (i % 2)) / steps;
        out.push(new THREE.Vector3(Math.sin(polar) * Math.cos(azimuth),
                                   Math.sin(polar) * Math.sin(azimuth), Math.cos(polar)));
      }
    }
    return out;
  })();

  function rounded_hull(core, rounding) {
    const points = [];
    for (const p of core) {
      if (rounding > 0) {
        for (const d of round_directions) points.push(p.clone().addScaledVector(d, rounding));
      } else {
        points.push(p);
      }
    }
    return new THREE.ConvexBufferGeometry(points);
  }

  function box_corners(h) {
    const out = [];
    for (const sx of [-1, 1]) for (const sy of [-1, 1]) for (const sz of [-1, 1]) {
      out.push(new THREE.Vector3(sx * h[0], sy * h[1], sz * h[2]));
    }
    return out;
  }

  // A hand shape's parameters as a mesh in the shape's frame (see viewer_page.hpp).
  function shape_geometry(s) {
    switch (s.type) {
      case 'sphere':
        return new THREE.SphereBufferGeometry(s.radius, 24, 16);
      case 'box':
        if (s.rounding > 0) return rounded_hull(box_corners(s.half), s.rounding);
        return new THREE.BoxBufferGeometry(2 * s.half[0], 2 * s.half[1], 2 * s.half[2]);
      case 'capsule':
        return rounded_hull([new THREE.Vector3(0, 0, -s.half_length), new THREE.Vector3(0, 0, s.half_length)],
                            s.rounding);
      case 'cylinder': {
        if (s.rounding > 0) {
          const rim = [];
          for (let j = 0; j < 24; ++j) {
            const a = 2 * Math.PI * j / 24;
            for (const z of [-s.half_height, s.half_height]) {
              rim.push(new THREE.Vector3(s.radius * Math.cos(a), s.radius * Math.sin(a), z));
            }
          }
          return rounded_hull(rim, s.rounding);
        }
        const g = new THREE.CylinderBufferGeometry(s.radius, s.radius, 2 * s.half_height, 32);
        g.rotateX(Math.PI / 2);
        return g;
      }
      case 'polytope': {
        const v = float32s(s.points);
        const core = [];
        for (let i = 0; i < v.length; i += 3) core.push(new THREE.Vector3(v[i], v[i + 1], v[i + 2]));
        return rounded_hull(core, s.rounding);
      }
      default:
        throw new Error('graspdb viewer: unknown shape type ' + s.type);
    }
  }

  // ---- the three.js scene ----------------------------------------------------------------------

  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(colours.background, 1);
  view.appendChild(renderer.domElement);

  const world = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 1, 0.001, 100);
  camera.up.set(0, 0, 1);
  world.add(camera);
  world.add(new THREE.HemisphereLight(0xffffff, 0x606060, 0.7));
  world.add(new THREE.AmbientLight(0xffffff, 0.2));
  // A key light that moves with the camera, from above its right shoulder (light and target
  // both in the camera's frame, so every view is lit alike).
  const key_light = new THREE.DirectionalLight(0xffffff, 0.6);
  key_light.position.set(0.5, 0.8, 0);
  key_light.target.position.set(0, 0, -1);
  camera.add(key_light, key_light.target);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.screenSpacePanning = true;
  controls.addEventListener('change', () => draw());

  const object_material = new THREE.MeshLambertMaterial({ color: colours.object, side: THREE.DoubleSide });
  // A little transparent, so that the object and the contacts show through the fingers.
  const hand_material = new THREE.MeshLambertMaterial({ color: colours.hand, transparent: true, opacity: 0.85 });
  const ghost_material = new THREE.MeshLambertMaterial({
    color: colours.ghost, transparent: true, opacity: 0.28, depthWrite: false });
  const contact_material = new THREE.MeshBasicMaterial({ color: colours.contact });
  const cone_material = new THREE.MeshLambertMaterial({
    color: colours.cone, transparent: true, opacity: 0.35, depthWrite: false, side: THREE.DoubleSide });

  const object_mesh = new THREE.Mesh(new THREE.BufferGeometry(), object_material);
  world.add(object_mesh);
  const hand_group = new THREE.Group();
  const ghost_group = new THREE.Group();
  const contact_group = new THREE.Group();
  const cone_group = new THREE.Group();
  world.add(hand_group, ghost_group, contact_group, cone_group);

  // Empties a group, freeing the geometries made for its children only (`userData.owned`).
  function empty(group) {
    while (group.children.length) {
      const child = group.children[group.children.length - 1];
      group.remove(child);
      if (child.userData.owned) child.geometry.dispose();
    }
  }

  const model_geometries = [];
  const hand_geometries = [];
  function model_geometry(m) {
    if (!model_geometries[m]) model_geometries[m] = object_geometry(scene_data.models[m]);
    return model_geometries[m];
  }
  function hand_shape_geometries(h) {
    if (!hand_geometries[h]) hand_geometries[h] = scene_data.hands[h].shapes.map(shape_geometry);
    return hand_geometries[h];
  }

  // Per set, decoded on first use: shape poses (grasp-major; the pre-grasp's shapes, then the
  // grasp's, each x y z qx qy qz qw) and contacts (x y z nx ny nz mu each).
  const decoded_sets = [];
  function decoded(set_index) {
    if (!decoded_sets[set_index]) {
      const s = scene_data.sets[set_index];
      decoded_sets[set_index] = { poses: float32s(s.poses), contacts: float32s(s.contacts), offsets: [] };
      let at = 0;
      for (const g of s.grasps) { decoded_sets[set_index].offsets.push(at); at += g.contacts; }
    }
    return decoded_sets[set_index];
  }

  function object_radius() {
    const set = scene_data.sets[state.set];
    return model_geometry(set.model).boundingSphere.radius * set.scale;
  }

  function place_hand(group, geometries, material, poses, first) {
    empty(group);
    for (let k = 0; k < geometries.length; ++k) {
      const mesh = new THREE.Mesh(geometries[k], material);
      const at = first + 7 * k;
      mesh.position.set(poses[at], poses[at + 1], poses[at + 2]);
      mesh.quaternion.set(poses[at + 3], poses[at + 4], poses[at + 5], poses[at + 6]);
      group.add(mesh);
    }
  }

  function place_contacts(set_index, grasp_index) {
    empty(contact_group);
    empty(cone_group);
    const set = scene_data.sets[set_index];
    const d = decoded(set_index);
    const r = object_radius();
    const point_geometry = new THREE.SphereBufferGeometry(0.03 * r, 12, 8);
    const cone_height = 0.25 * r;
    const count = set.grasps[grasp_index].contacts;
    for (let c = 0; c < count; ++c) {
      const at = 7 * (d.offsets[grasp_index] + c);
      const p = new THREE.Vector3(d.contacts[at], d.contacts[at + 1], d.contacts[at + 2]);
      const n = new THREE.Vector3(d.contacts[at + 3], d.contacts[at + 4], d.contacts[at + 5]).normalize();
      const mu = d.contacts[at + 6];
      const dot = new THREE.Mesh(point_geometry, contact_material);
      dot.position.copy(p);
      dot.userData.owned = c === 0;
      contact_group.add(dot);
      // The inward normal as an arrow ending at the contact, drawn outside the object.
      const length = 0.35 * r;
      contact_group.add(new THREE.ArrowHelper(n, p.clone().addScaledVector(n, -length), length,
                                              colours.normal, 0.3 * length, 0.15 * length));
      // The friction cone (half-angle atan mu) with its apex at the contact, opening outwards:
      // the forces the finger can push with, reversed so that the cone is not inside the object.
      if (mu > 0) {
        const cone = new THREE.Mesh(new THREE.ConeBufferGeometry(mu * cone_height, cone_height, 24, 1, true),
                                    cone_material);
        cone.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), n);
        cone.position.copy(p).addScaledVector(n, -0.5 * cone_height);
        cone.userData.owned = true;
        cone_group.add(cone);
      }
    }
  }

  // ---- state, fitting and drawing ----------------------------------------------------------

  const state = { set: 0, row: 0, ghost: true, contacts: true, cones: true, hand: true };
  let frame_waiters = [];

  function draw() {
    renderer.render(world, camera);
    const waiters = frame_waiters;
    frame_waiters = [];
    if (waiters.length) requestAnimationFrame(() => waiters.forEach((resolve) => resolve()));
  }
  function drawn() {
    return new Promise((resolve) => { frame_waiters.push(resolve); draw(); });
  }

  function resize() {
    const w = Math.max(1, view.clientWidth), h = Math.max(1, view.clientHeight);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }

  const default_direction = new THREE.Vector3(1, -1.3, 0.9).normalize();
  function fit(box, direction) {
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const radius = Math.max(sphere.radius, 1e-6);
    const half_fov = THREE.MathUtils ? THREE.MathUtils.degToRad(camera.fov / 2) : THREE.Math.degToRad(camera.fov / 2);
    const fov = Math.min(half_fov, Math.atan(Math.tan(half_fov) * camera.aspect));
    const distance = 1.08 * radius / Math.sin(fov);
    camera.position.copy(sphere.center).addScaledVector(direction, distance);
    camera.near = distance / 100;
    camera.far = distance * 100;
    camera.updateProjectionMatrix();
    controls.target.copy(sphere.center);
    controls.update();
  }
  function current_direction() {
    return camera.position.clone().sub(controls.target).normalize();
  }
  function fit_object() {
    fit(new THREE.Box3().setFromObject(object_mesh), current_direction());
  }
  // The view across the grasp: from the side of the line from the object to the palm (so the
  // palm does not hide the object), a little above it and a little away from the hand.
  function grasp_direction() {
    if (!hand_group.children.length) return default_direction;
    const object_centre = new THREE.Box3().setFromObject(object_mesh).getCenter(new THREE.Vector3());
    const to_palm = hand_group.children[0].position.clone().sub(object_centre);
    if (to_palm.lengthSq() === 0) return default_direction;
    to_palm.normalize();
    const side = new THREE.Vector3(0, 0, 1).cross(to_palm);
    if (side.lengthSq() < 1e-6) side.set(1, 0, 0).cross(to_palm);
    side.normalize();
    const up = to_palm.clone().cross(side);
    return side.addScaledVector(up, 0.45).addScaledVector(to_palm, -0.3).normalize();
  }
  function reset_view() {
    const box = new THREE.Box3().setFromObject(object_mesh);
    if (state.hand && hand_group.children.length) box.expandByObject(hand_group);
    fit(box, grasp_direction());
  }

  function show_set(set_index) {
    state.set = set_index;
    const set = scene_data.sets[set_index];
    const model = scene_data.models[set.model];
    object_mesh.geometry = model_geometry(set.model);
    object_mesh.scale.setScalar(set.scale);
    object_mesh.position.set(model.center[0], model.center[1], model.center[2]).multiplyScalar(1 - set.scale);
    fill_table();
    show_row(0);
  }

  function show_row(row) {
    const set = scene_data.sets[state.set];
    for (const group of [hand_group, ghost_group, contact_group, cone_group]) empty(group);
    state.row = Math.max(0, Math.min(row, set.grasps.length - 1));
    if (set.grasps.length) {
      const d = decoded(state.set);
      const geometries = hand_shape_geometries(set.hand);
      const per_grasp = 14 * geometries.length;
      place_hand(ghost_group, geometries, ghost_material, d.poses, per_grasp * state.row);
      place_hand(hand_group, geometries, hand_material, d.poses, per_grasp * state.row + 7 * geometries.length);
      place_contacts(state.set, state.row);
    }
    hand_group.visible = state.hand;
    ghost_group.visible = state.ghost;
    contact_group.visible = state.contacts;
    cone_group.visible = state.cones;
    const rows = document.querySelectorAll('#grasps tbody tr');
    rows.forEach((tr, i) => tr.classList.toggle('selected', i === state.row));
    if (rows[state.row]) rows[state.row].scrollIntoView({ block: 'nearest' });
    return drawn();
  }

  // ---- the panel ---------------------------------------------------------------------------

  function fill_table() {
    const set = scene_data.sets[state.set];
    const sourced = set.grasps.some((g) => g.neighbour);
    const table = document.getElementById('grasps');
    table.textContent = '';
    const head = element('tr');
    const columns = ['rank', 'epsilon', 'volume', 'contacts'].concat(sourced ? ['neighbour', 'scale'] : [], ['id']);
    for (const c of columns) head.appendChild(element('th', c === 'neighbour' || c === 'id' ? { class: 'text' } : {}, c));
    table.appendChild(element('thead')).appendChild(head);
    const body = table.appendChild(element('tbody'));
    set.grasps.forEach((g, i) => {
      const tr = element('tr');
      tr.appendChild(element('td', {}, String(i + 1)));
      tr.appendChild(element('td', {}, number_text(g.epsilon, 4)));
      tr.appendChild(element('td', {}, number_text(g.volume, 3)));
      tr.appendChild(element('td', {}, String(g.contacts)));
      if (sourced) {
        tr.appendChild(element('td', { class: 'text' }, g.neighbour || ''));
        tr.appendChild(element('td', {}, number_text(g.neighbour_scale, 3)));
      }
      tr.appendChild(element('td', { class: 'text' }, g.id));
      tr.addEventListener('click', () => show_row(i));
      body.appendChild(tr);
    });
    document.getElementById('empty').style.display = set.grasps.length ? 'none' : 'block';
    const hand = scene_data.hands[set.hand].name;
    document.getElementById('summary').textContent =
      scene_data.models[set.model].name + ' \u00b7 scale ' + set.scale + ' \u00b7 ' + hand + ' \u00b7 ' +
      set.grasps.length + (set.grasps.length === 1 ? ' grasp' : ' grasps');
  }

  function sets_where(test) {
    const out = [];
    scene_data.sets.forEach((s, i) => { if (test(s)) out.push(i); });
    return out;
  }
  function unique(values) { return values.filter((v, i) => values.indexOf(v) === i); }

  // The model, scale and hand choosers: each offers what the choices before it leave.
  const choosers = { model: document.getElementById('model'), scale: document.getElementById('scale'),
                     hand: document.getElementById('hand') };
  function fill_chooser(select, values, label, chosen) {
    select.textContent = '';
    for (const v of values) {
      const option = element('option', { value: String(v) }, label(v));
      if (v === chosen) option.selected = true;
      select.appendChild(option);
    }
  }
  function sync_choosers() {
    const set = scene_data.sets[state.set];
    fill_chooser(choosers.model, unique(scene_data.sets.map((s) => s.model)),
                 (m) => scene_data.models[m].name, set.model);
    fill_chooser(choosers.scale, unique(sets_where((s) => s.model === set.model).map((i) => scene_data.sets[i].scale)),
                 (s) => String(s), set.scale);
    fill_chooser(choosers.hand,
                 unique(sets_where((s) => s.model === set.model && s.scale === set.scale).map((i) => scene_data.sets[i].hand)),
                 (h) => scene_data.hands[h].name, set.hand);
    document.getElementById('choose').style.display = scene_data.sets.length > 1 ? 'flex' : 'none';
  }
  function choose_set(model, scale, hand) {
    const exact = sets_where((s) => s.model === model && s.scale === scale && s.hand === hand);
    const near = exact.length ? exact : sets_where((s) => s.model === model && s.scale === scale);
    const any = near.length ? near : sets_where((s) => s.model === model);
    if (!any.length) return Promise.reject(new Error('graspdb viewer: no such model'));
    show_set(any[0]);
    sync_choosers();
    fit_object();
    return drawn();
  }
  function on_choice() {
    choose_set(Number(choosers.model.value), Number(choosers.scale.value), Number(choosers.hand.value));
  }
  for (const k in choosers) choosers[k].addEventListener('change', on_choice);

  function toggle(id, key, group) {
    const box = document.getElementById(id);
    box.checked = state[key];
    box.addEventListener('change', () => { state[key] = box.checked; group.visible = box.checked; draw(); });
  }
  toggle('show-hand', 'hand', hand_group);
  toggle('show-ghost', 'ghost', ghost_group);
  toggle('show-contacts', 'contacts', contact_group);
  toggle('show-cones', 'cones', cone_group);
  document.getElementById('reset-view').addEventListener('click', () => { reset_view(); draw(); });
  document.getElementById('fit-object').addEventListener('click', () => { fit_object(); draw(); });
  document.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'SELECT') return;
    if (e.key === 'ArrowDown' || e.key === 'j') { show_row(state.row + 1); e.preventDefault(); }
    if (e.key === 'ArrowUp' || e.key === 'k') { show_row(state.row - 1); e.preventDefault(); }
  });

  function set_picture_mode(on) {
    document.body.classList.toggle('picture', !!on);
    resize();
    reset_view();
    return drawn();
  }
  window.addEventListener('resize', () => { resize(); draw(); });

  // ---- start ---------------------------------------------------------------------------------

  document.getElementById('title').textContent = scene_data.title;
  document.title = scene_data.title + ' \u2013 graspdb';
  const hash = new URLSearchParams(window.location.hash.slice(1));
  if (hash.has('picture')) document.body.classList.add('picture');
  resize();
  show_set(0);
  sync_choosers();
  if (hash.has('grasp')) show_row(Number(hash.get('grasp')) || 0);
  reset_view();
  const ready = drawn().then(() => { document.body.dataset.ready = 'true'; return true; });

  window.graspdbViewer = {
    ready: ready,
    objectColor: [(colours.object >> 16) & 255, (colours.object >> 8) & 255, colours.object & 255],
    rowCount: () => document.querySelectorAll('#grasps tbody tr').length,
    graspCount: () => scene_data.sets[state.set].grasps.length,
    select: (i) => show_row(i),
    selected: () => state.row,
    choices: () => ({
      models: unique(scene_data.sets.map((s) => scene_data.models[s.model].name)),
      scales: unique(scene_data.sets.map((s) => s.scale)),
      hands: unique(scene_data.sets.map((s) => scene_data.hands[s.hand].name)),
    }),
    choose: (model, scale, hand) => choose_set(scene_data.models.findIndex((m) => m.name === model), scale,
                                               scene_data.hands.findIndex((h) => h.name === hand)),
    setPictureMode: set_picture_mode,
    resetView: () => { reset_view(); return drawn(); },
    fitObject: () => { fit_object(); return drawn(); },
  };
})();
