// The lscnn viewer page: similarity maps and correspondences (see web/README.md).

import { ShapeBook, hasApiKey, json, npy, setApiKey } from './api.js';
import { distanceColors, drawColorBar, positionColors } from './colors.js';
import { View3D } from './view3d.js';

const $ = (id) => document.getElementById(id);
const book = new ShapeBook();
const ACCEPT = '.off,.ply,.obj,.stl,.glb,.gltf,.xyz,.txt,.pts';

function setStatus(el, state, text) {
  el.dataset.state = state;
  el.textContent = text;
}

const seconds = (t0) => `${((performance.now() - t0) / 1000).toFixed(1)} s`;

/** File input + stored-shape select + id field; calls onShape(entry, geometry). */
function makePicker(root, label, status, onShape) {
  root.innerHTML = '';
  const name = document.createElement('span');
  name.className = 'name';
  name.textContent = label;
  const fileLabel = document.createElement('label');
  fileLabel.textContent = 'upload';
  const file = document.createElement('input');
  file.type = 'file';
  file.accept = ACCEPT;
  fileLabel.append(file);
  const storedLabel = document.createElement('label');
  storedLabel.textContent = 'or a stored shape';
  const select = document.createElement('select');
  storedLabel.append(select);
  const idLabel = document.createElement('label');
  idLabel.textContent = 'or its id';
  const idField = document.createElement('input');
  idField.type = 'text';
  idField.placeholder = 'shape id';
  idField.spellcheck = false;
  idLabel.append(idField);
  root.append(name, fileLabel, storedLabel, idLabel);

  let current = null;
  const fillSelect = () => {
    select.innerHTML = '';
    const none = new Option('—', '');
    select.add(none);
    for (const e of book.entries) {
      const kind = e.is_point_cloud ? 'points' : 'vertices';
      select.add(new Option(`${e.name} (${e.n_vertices} ${kind})`, e.id));
    }
    select.value = current && book.entries.some((e) => e.id === current) ? current : '';
  };
  book.onChange(fillSelect);
  fillSelect();

  const show = async (getEntry, what) => {
    const t0 = performance.now();
    setStatus(status, 'busy', `${label}: ${what}…`);
    try {
      const entry = await getEntry();
      setStatus(status, 'busy', `${label}: loading ${entry.name}…`);
      const geo = await book.load(entry.id);
      current = entry.id;
      fillSelect();
      idField.value = entry.id;
      onShape(entry, geo, seconds(t0));
    } catch (err) {
      setStatus(status, 'error', `${label}: ${err.message}`);
    }
  };
  file.addEventListener('change', () => {
    const f = file.files[0];
    if (f) show(() => book.upload(f), `uploading ${f.name}`);
  });
  select.addEventListener('change', () => {
    if (select.value) show(() => book.byId(select.value), 'fetching');
  });
  idField.addEventListener('change', () => {
    const id = idField.value.trim();
    if (id && id !== current) show(() => book.byId(id), 'fetching');
  });
  return { get id() { return current; } };
}

async function loadModels() {
  const { default: def, models } = await json('/models');
  for (const select of document.querySelectorAll('select.model')) {
    select.innerHTML = '';
    if (def === 'auto') select.add(new Option('auto (best for the input)', 'auto', true, true));
    for (const m of models) {
      const label = [m.name, 'spectral'].includes(m.kind) ? m.name : `${m.name} (${m.kind})`;
      select.add(new Option(label, m.name, m.name === def, m.name === def));
    }
  }
}

// ---------------------------------------------------------------- similarity
function similarityPanel() {
  const status = $('sim-status');
  const view = new View3D($('sim-view'));
  const model = $('sim-model');
  const bar = document.querySelector('#similarity .bar');
  drawColorBar($('sim-colorbar'));
  const range = $('sim-range');
  let vertex = null;
  let last = null;
  let seq = 0;
  window.lscnnViewer = { ...(window.lscnnViewer || {}), similarity: view };

  const picker = makePicker($('sim-picker'), 'Shape', status, (entry, geo, took) => {
    view.setShape(geo);
    vertex = null;
    last = null;
    bar.classList.remove('shown');
    const what = geo.is_point_cloud ? 'a point' : 'a vertex';
    setStatus(status, 'ready', `${entry.name}: ${geo.n_vertices} vertices (${took}). Click ${what}.`);
  });

  const run = async () => {
    if (vertex === null || !picker.id) return;
    const mine = ++seq;
    const t0 = performance.now();
    view.setMarker(vertex);
    setStatus(status, 'busy', `similarity to vertex ${vertex} (${model.value}); the first request on a shape computes its spectrum…`);
    const form = new FormData();
    form.append('shape_id', picker.id);
    form.append('vertex', String(vertex));
    form.append('model', model.value);
    try {
      const { data } = await npy('/similarity', { method: 'POST', body: form });
      if (mine !== seq) return;
      last = { data, vertex, model: model.value };
      paint();
      setStatus(status, 'done', `vertex ${vertex}, ${model.value}: ${seconds(t0)}. Bright = similar. Click another point, drag to orbit, scroll to zoom.`);
    } catch (err) {
      if (mine === seq) setStatus(status, 'error', err.message);
    }
  };
  const paint = () => {
    if (!last) return;
    const fraction = Number(range.value);
    const { rgb, lo, hi } = distanceColors(last.data, fraction);
    view.setColors(rgb);
    view.setMarker(last.vertex);
    $('sim-min').textContent = lo.toPrecision(3);
    $('sim-max').textContent = (fraction < 1 ? '≥ ' : '') + hi.toPrecision(3);
    const which = fraction < 1 ? ` (closest ${Math.round(fraction * 100)}% coloured)` : '';
    $('sim-title').textContent = `${last.model} descriptor distance from vertex ${last.vertex}${which}`;
    bar.classList.add('shown');
  };
  range.addEventListener('change', paint);
  view.onPick = (v) => {
    vertex = v;
    run();
  };
  model.addEventListener('change', run);
}

// ------------------------------------------------------------ correspondence
function correspondencePanel() {
  const status = $('corr-status');
  const src = new View3D($('src-view'));
  const tgt = new View3D($('tgt-view'));
  const runButton = $('corr-run');
  const link = $('corr-link');
  window.lscnnViewer = { ...(window.lscnnViewer || {}), source: src, target: tgt };
  const geos = {};
  let following = false;
  const sync = (from, to) => () => {
    if (!link.checked || following) return;
    following = true;
    to.follow(from);
    following = false;
  };
  src.controls.addEventListener('change', sync(src, tgt));
  tgt.controls.addEventListener('change', sync(tgt, src));

  const ready = () => {
    runButton.disabled = !(source.id && target.id);
  };
  const source = makePicker($('src-picker'), 'Source', status, (entry, geo, took) => {
    geos.source = geo;
    src.setShape(geo);
    src.setColors(positionColors(geo.vertices));
    if (link.checked) tgt.follow(src);
    setStatus(status, 'ready', `source ${entry.name}: ${geo.n_vertices} vertices (${took})`);
    ready();
  });
  const target = makePicker($('tgt-picker'), 'Target', status, (entry, geo, took) => {
    geos.target = geo;
    tgt.setShape(geo);
    if (link.checked) tgt.follow(src);
    setStatus(status, 'ready', `target ${entry.name}: ${geo.n_vertices} vertices (${took})`);
    ready();
  });

  runButton.addEventListener('click', async () => {
    const method = $('corr-method').value;
    const model = $('corr-model').value;
    const t0 = performance.now();
    runButton.disabled = true;
    setStatus(status, 'busy', `${method} correspondence with ${model}; cold shapes need their spectra first…`);
    // Ask for the map target -> source: it names a source vertex for every target vertex,
    // so each target vertex takes the colour of its match on the source.
    const form = new FormData();
    form.append('source_id', target.id);
    form.append('target_id', source.id);
    form.append('method', method);
    form.append('model', model);
    try {
      const { data: map } = await npy('/correspond', { method: 'POST', body: form });
      const colors = positionColors(geos.source.vertices);
      const out = new Float32Array(3 * map.length);
      for (let j = 0; j < map.length; j++) out.set(colors.subarray(3 * map[j], 3 * map[j] + 3), 3 * j);
      tgt.setColors(out);
      const used = new Set(map).size;
      setStatus(status, 'done', `${method} (${model}): ${map.length} target vertices coloured from ${used} distinct source vertices in ${seconds(t0)}.`);
    } catch (err) {
      setStatus(status, 'error', err.message);
    } finally {
      ready();
    }
  });
}

// ---------------------------------------------------------------------- tabs
function tabs() {
  const buttons = [...document.querySelectorAll('nav [data-tab]')];
  const select = (name) => {
    for (const b of buttons) {
      const on = b.dataset.tab === name;
      b.setAttribute('aria-selected', String(on));
      $(b.dataset.tab).hidden = !on;
    }
  };
  for (const b of buttons) {
    b.addEventListener('click', () => {
      history.replaceState(null, '', `#${b.dataset.tab}`);
      select(b.dataset.tab);
    });
  }
  const initial = location.hash.slice(1);
  select(buttons.some((b) => b.dataset.tab === initial) ? initial : 'similarity');
}

function start() {
  tabs();
  similarityPanel();
  correspondencePanel();
  const models = () => loadModels()
    .then(() => {
      document.body.dataset.ready = 'true';
      setStatus($('sim-status'), 'idle', 'Upload a mesh or point cloud, or pick a stored shape, then click on it.');
    })
    .catch((err) => setStatus($('sim-status'), 'error', `models: ${err.message}`));
  const key = $('api-key');
  key.hidden = !hasApiKey();
  document.addEventListener('lscnn:unauthorized', () => {
    key.hidden = false;
    key.focus();
  });
  key.addEventListener('change', () => {
    setApiKey(key.value.trim());
    models();
  });
  models();
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
