// One 3D view: a mesh (or point cloud) in the server's vertex order, orbit/zoom, vertex picking.

import {
  BufferAttribute, BufferGeometry, Color, DirectionalLight, DoubleSide, HemisphereLight, Mesh,
  MeshStandardMaterial, PerspectiveCamera, Points, PointsMaterial, Raycaster, Scene, SphereGeometry,
  SRGBColorSpace, Vector2, Vector3, WebGLRenderer, MeshBasicMaterial,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { BASE_COLOR } from './colors.js';

const scratch = new Color();

export class View3D {
  constructor(container) {
    this.container = container;
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xffffff, 1);
    container.appendChild(this.renderer.domElement);

    this.scene = new Scene();
    this.camera = new PerspectiveCamera(30, 1, 0.01, 100);
    this.camera.position.set(0, 0, 4.2);
    this.scene.add(new HemisphereLight(0xffffff, 0x8a8a8a, 1.6));
    this.headlight = new DirectionalLight(0xffffff, 1.6);
    this.camera.add(this.headlight);
    this.headlight.position.set(0.5, 1, 1);
    this.scene.add(this.camera);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.render());

    this.object = null;
    this.marker = null;
    this.onPick = null;
    this.raycaster = new Raycaster();

    const canvas = this.renderer.domElement;
    let down = null;
    canvas.addEventListener('pointerdown', (e) => {
      down = { x: e.clientX, y: e.clientY, t: performance.now() };
    });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || !this.onPick) return;
      const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y);
      const quick = performance.now() - down.t < 600;
      down = null;
      if (moved < 5 && quick) {
        const vertex = this.pick(e.clientX, e.clientY);
        if (vertex !== null) this.onPick(vertex);
      }
    });

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = this.container.clientWidth;
    const h = this.container.clientHeight;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  /** Show a shape from GET /shapes/{id}/geometry, centred and scaled to the unit sphere. */
  setShape(geo) {
    if (this.object) {
      this.scene.remove(this.object);
      this.object.geometry.dispose();
      this.object.material.dispose();
    }
    this.clearMarker();
    const n = geo.vertices.length;
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (const v of geo.vertices) {
      for (let k = 0; k < 3; k++) {
        lo[k] = Math.min(lo[k], v[k]);
        hi[k] = Math.max(hi[k], v[k]);
      }
    }
    const centre = lo.map((l, k) => (l + hi[k]) / 2);
    let radius = 0;
    for (const v of geo.vertices) {
      radius = Math.max(radius, Math.hypot(v[0] - centre[0], v[1] - centre[1], v[2] - centre[2]));
    }
    radius = radius || 1;
    const positions = new Float32Array(3 * n);
    geo.vertices.forEach((v, i) => {
      for (let k = 0; k < 3; k++) positions[3 * i + k] = (v[k] - centre[k]) / radius;
    });
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(positions, 3));
    geometry.setAttribute('color', new BufferAttribute(new Float32Array(3 * n), 3));
    this.n = n;
    this.isPointCloud = geo.is_point_cloud;
    if (geo.is_point_cloud) {
      // points about as big as their spacing on a unit sphere, so the cloud reads as a surface
      const spacing = Math.min(0.2, Math.max(0.005, Math.sqrt((4 * Math.PI) / n)));
      const material = new PointsMaterial({
        size: 1.1 * spacing, vertexColors: true, sizeAttenuation: true,
      });
      this.object = new Points(geometry, material);
      this.raycaster.params.Points.threshold = spacing;
      this.spacing = spacing;
    } else {
      const index = new Uint32Array(3 * geo.faces.length);
      geo.faces.forEach((f, i) => index.set(f, 3 * i));
      geometry.setIndex(new BufferAttribute(index, 1));
      geometry.computeVertexNormals();
      const material = new MeshStandardMaterial({
        vertexColors: true, roughness: 0.85, metalness: 0, side: DoubleSide,
      });
      this.object = new Mesh(geometry, material);
    }
    this.scene.add(this.object);
    this.fill(BASE_COLOR);
    this.controls.target.set(0, 0, 0);
    this.camera.position.set(0, 0, 4.2);
    this.camera.up.set(0, 1, 0);
    this.controls.update();
    this.render();
  }

  fill(rgb) {
    const colors = new Float32Array(3 * this.n);
    for (let i = 0; i < this.n; i++) colors.set(rgb, 3 * i);
    this.setColors(colors);
  }

  /** Per-vertex sRGB colours (Float32Array of 3N). */
  setColors(rgb) {
    if (!this.object) return;
    const attr = this.object.geometry.getAttribute('color');
    for (let i = 0; i < this.n; i++) {
      scratch.setRGB(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2], SRGBColorSpace);
      attr.setXYZ(i, scratch.r, scratch.g, scratch.b);
    }
    attr.needsUpdate = true;
    this.render();
  }

  vertexPosition(i) {
    const p = this.object.geometry.getAttribute('position');
    return [p.getX(i), p.getY(i), p.getZ(i)];
  }

  setMarker(i) {
    if (!this.marker) {
      this.marker = new Mesh(
        new SphereGeometry(0.025, 16, 12),
        new MeshBasicMaterial({ color: 0xe4002b }),
      );
      this.scene.add(this.marker);
    }
    this.marker.position.set(...this.vertexPosition(i));
    this.marker.visible = true;
    this.render();
  }

  clearMarker() {
    if (this.marker) this.marker.visible = false;
  }

  /** The vertex under a client-space point, or null. */
  pick(clientX, clientY) {
    if (!this.object) return null;
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new Vector2(
      ((clientX - rect.left) / rect.width) * 2 - 1,
      -((clientY - rect.top) / rect.height) * 2 + 1,
    );
    this.raycaster.setFromCamera(ndc, this.camera);
    const wasVisible = this.marker?.visible;
    if (this.marker) this.marker.visible = false;
    const hits = this.raycaster.intersectObject(this.object, false);
    if (this.marker) this.marker.visible = wasVisible;
    if (!hits.length) return null;
    const hit = hits[0];
    if (this.isPointCloud) {
      // of the points near the ray in the front layer, the one nearest the ray
      const front = hits.filter((h) => h.distance < hit.distance + this.spacing);
      front.sort((p, q) => p.distanceToRay - q.distanceToRay);
      return front[0].index;
    }
    let best = null;
    let bestD = Infinity;
    for (const i of [hit.face.a, hit.face.b, hit.face.c]) {
      const [x, y, z] = this.vertexPosition(i);
      const d = hit.point.distanceToSquared({ x, y, z });
      if (d < bestD) {
        bestD = d;
        best = i;
      }
    }
    return best;
  }

  /** Client-space position of vertex i (for scripted clicks), or null. */
  project(i) {
    if (!this.object) return null;
    const v = new Vector3(...this.vertexPosition(i)).project(this.camera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    return {
      x: rect.left + ((v.x + 1) / 2) * rect.width,
      y: rect.top + ((1 - v.y) / 2) * rect.height,
    };
  }

  /** Follow another view's camera (for side-by-side comparison). */
  follow(other) {
    this.camera.position.copy(other.camera.position);
    this.camera.quaternion.copy(other.camera.quaternion);
    this.camera.up.copy(other.camera.up);
    this.controls.target.copy(other.controls.target);
    this.camera.updateMatrixWorld();
    this.render();
  }
}
