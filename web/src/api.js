// Talking to the lscnn service: errors as {error, detail}, .npy bodies, shape geometry.

export const NPY = 'application/x-npy';

export class ApiError extends Error {
  constructor(status, code, detail) {
    super(code ? `${code}: ${detail}` : detail);
    this.status = status;
    this.code = code;
  }
}

// With LSCNN_API_KEY set the service wants X-API-Key on every API call (the page
// itself is public); the key lives in this tab's sessionStorage only.
const KEY = 'lscnn.viewer.apiKey';
let apiKey = '';
try {
  apiKey = sessionStorage.getItem(KEY) || '';
} catch {
  // storage disabled: ask again after a reload
}

export function setApiKey(key) {
  apiKey = key;
  try {
    sessionStorage.setItem(KEY, key);
  } catch {
    // keep it in memory only
  }
}

export const hasApiKey = () => Boolean(apiKey);

export async function request(path, options = {}) {
  const headers = new Headers(options.headers || {});
  if (apiKey) headers.set('X-API-Key', apiKey);
  let response;
  try {
    response = await fetch(path, { ...options, headers });
  } catch (err) {
    throw new ApiError(0, 'network', `could not reach the service (${err.message})`);
  }
  if (!response.ok) {
    let code = 'http_error';
    let detail = `${response.status} ${response.statusText}`;
    try {
      const body = await response.json();
      if (body && body.error) ({ error: code, detail } = body);
    } catch {
      // not JSON: keep the status line
    }
    if (response.status === 401) document.dispatchEvent(new CustomEvent('lscnn:unauthorized'));
    throw new ApiError(response.status, code, detail);
  }
  return response;
}

export async function json(path, options) {
  return (await request(path, options)).json();
}

/** Parse a little-endian, C-order .npy body into {shape, data} (a typed array). */
export function parseNpy(buffer) {
  const bytes = new Uint8Array(buffer);
  const magic = String.fromCharCode(...bytes.subarray(1, 6));
  if (bytes[0] !== 0x93 || magic !== 'NUMPY') throw new Error('response is not a .npy file');
  const view = new DataView(buffer);
  const major = bytes[6];
  const headerLen = major === 1 ? view.getUint16(8, true) : view.getUint32(8, true);
  const start = major === 1 ? 10 : 12;
  const header = new TextDecoder('latin1').decode(bytes.subarray(start, start + headerLen));
  const descr = /'descr':\s*'([^']+)'/.exec(header)?.[1];
  const dims = /'shape':\s*\(([^)]*)\)/.exec(header)?.[1];
  if (!descr || dims === undefined) throw new Error(`bad .npy header ${header}`);
  if (/'fortran_order':\s*True/.test(header)) throw new Error('Fortran-order .npy is not supported');
  const shape = dims.split(',').map((s) => s.trim()).filter(Boolean).map(Number);
  const count = shape.reduce((a, b) => a * b, 1);
  const body = buffer.slice(start + headerLen);
  const types = {
    '<f4': Float32Array, '<f8': Float64Array, '<i4': Int32Array, '|u1': Uint8Array,
    '<i8': BigInt64Array, '<u4': Uint32Array,
  };
  const Type = types[descr];
  if (!Type) throw new Error(`unsupported .npy dtype ${descr}`);
  let data = new Type(body, 0, count);
  if (Type === BigInt64Array) data = Int32Array.from(data, (v) => Number(v));
  return { shape, data };
}

export async function npy(path, options = {}) {
  const headers = { ...(options.headers || {}), Accept: NPY };
  const response = await request(path, { ...options, headers });
  return parseNpy(await response.arrayBuffer());
}

/** Everything the page knows about the shapes it has met: ids, names, geometry. */
export class ShapeBook {
  constructor(storageKey = 'lscnn.viewer.shapes') {
    this.key = storageKey;
    this.geometry = new Map();
    this.listeners = new Set();
    try {
      this.entries = JSON.parse(localStorage.getItem(this.key) || '[]');
    } catch {
      this.entries = [];
    }
  }

  onChange(fn) {
    this.listeners.add(fn);
  }

  _save() {
    try {
      localStorage.setItem(this.key, JSON.stringify(this.entries.slice(0, 30)));
    } catch {
      // storage full or disabled: the list lives for this page only
    }
    for (const fn of this.listeners) fn(this.entries);
  }

  remember(info, name) {
    const entry = {
      id: info.shape_id, name: name || info.shape_id.slice(0, 8),
      n_vertices: info.n_vertices, is_point_cloud: info.is_point_cloud,
    };
    this.entries = [entry, ...this.entries.filter((e) => e.id !== entry.id)];
    this._save();
    return entry;
  }

  forget(id) {
    this.entries = this.entries.filter((e) => e.id !== id);
    this.geometry.delete(id);
    this._save();
  }

  async upload(file) {
    const form = new FormData();
    form.append('file', file, file.name);
    const info = await json('/shapes', { method: 'POST', body: form });
    return this.remember(info, file.name);
  }

  async byId(id) {
    const info = await json(`/shapes/${encodeURIComponent(id)}`);
    const known = this.entries.find((e) => e.id === id);
    return this.remember(info, known?.name);
  }

  async load(id) {
    if (!this.geometry.has(id)) {
      try {
        this.geometry.set(id, await json(`/shapes/${encodeURIComponent(id)}/geometry`));
      } catch (err) {
        if (err.status === 404) this.forget(id);
        throw err;
      }
    }
    return this.geometry.get(id);
  }
}
