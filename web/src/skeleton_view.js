// The 3D view: a ground grid, the skeleton as cylinders (bones) and spheres (joints) coloured by
// the current segment, the root's path on the ground coloured per segment, and an orbit camera
// that follows the character.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { segmentColor } from './motion.js';

const UP = new THREE.Vector3(0, 1, 0);

// The floor: a plane textured with 0.5 m cells (a texture rather than grid lines, which some
// software rasterisers drop when a line reaches behind the camera).
function groundGrid(renderer) {
  const size = 64;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const g = canvas.getContext('2d');
  g.fillStyle = '#1c2025';
  g.fillRect(0, 0, size, size);
  g.fillStyle = '#3c4550';
  g.fillRect(0, 0, size, 2);
  g.fillRect(0, 0, 2, size);
  const texture = new THREE.CanvasTexture(canvas);
  texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
  texture.repeat.set(120, 120);  // 60 m / 0.5 m cells
  texture.anisotropy = renderer.capabilities.getMaxAnisotropy();
  texture.colorSpace = THREE.SRGBColorSpace;
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(60, 60), new THREE.MeshBasicMaterial({ map: texture }));
  floor.rotation.x = -Math.PI / 2;
  return floor;
}

export class SkeletonView {
  constructor(canvas) {
    this.canvas = canvas;
    // preserveDrawingBuffer: the page (and its browser test) can read back what is shown.
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#16191d');
    this.scene.fog = new THREE.Fog('#16191d', 12, 30);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.05, 100);
    this.camera.position.set(2.2, 1.5, 3.0);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.set(0, 0.9, 0);
    this.controls.enableDamping = true;
    this.controls.update();

    this.scene.add(new THREE.HemisphereLight('#dfe8ff', '#30343a', 1.6));
    const sun = new THREE.DirectionalLight('#ffffff', 2.0);
    sun.position.set(3, 6, 4);
    this.scene.add(sun);
    this.scene.add(groundGrid(this.renderer));

    this.shadow = new THREE.Mesh(new THREE.CircleGeometry(0.35, 32),
      new THREE.MeshBasicMaterial({ color: '#000000', transparent: true, opacity: 0.35, depthWrite: false }));
    this.shadow.rotation.x = -Math.PI / 2;
    this.shadow.position.y = 0.003;
    this.scene.add(this.shadow);

    this.material = new THREE.MeshStandardMaterial({ color: segmentColor(0), roughness: 0.55, metalness: 0.05 });
    this.jointMaterial = new THREE.MeshStandardMaterial({ color: '#e6e8eb', roughness: 0.4 });
    this.bones = [];
    this.joints = [];
    this.path = null;
    this.lastRoot = null;
    this._a = new THREE.Vector3();
    this._b = new THREE.Vector3();
    this.resize();
    new ResizeObserver(() => this.resize()).observe(canvas);
  }

  resize() {
    const w = this.canvas.clientWidth || 1, h = this.canvas.clientHeight || 1;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  // (Re)builds the meshes for a skeleton: one cylinder per bone (joint -> parent), one sphere per joint.
  setSkeleton(motion) {
    for (const m of [...this.bones, ...this.joints]) this.scene.remove(m.mesh || m);
    this.bones = [];
    this.joints = [];
    const bone = new THREE.CylinderGeometry(1, 1, 1, 12);
    bone.translate(0, 0.5, 0);  // from its base at the parent to its tip at the child
    motion.parents.forEach((p, j) => {
      if (p < 0) return;
      const mesh = new THREE.Mesh(bone, this.material);
      this.scene.add(mesh);
      this.bones.push({ mesh, joint: j, parent: p });
    });
    const ball = new THREE.SphereGeometry(1, 16, 12);
    motion.jointNames.forEach((name, j) => {
      const mesh = new THREE.Mesh(ball, /head/i.test(name) ? this.material : this.jointMaterial);
      mesh.scale.setScalar(/head/i.test(name) ? 0.085 : 0.03);
      this.scene.add(mesh);
      this.joints.push(mesh);
    });
    this.lastRoot = null;
  }

  // The root's ground path, coloured per segment.
  setPath(motion) {
    if (this.path) this.scene.remove(this.path);
    const positions = [], colors = [];
    const c = new THREE.Color();
    for (let t = 0; t < motion.nFrames; ++t) {
      motion.position(t, 0, this._a);
      positions.push(this._a.x, 0.005, this._a.z);
      c.set(segmentColor(motion.segmentAt(t)));
      colors.push(c.r, c.g, c.b);
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
    this.path = new THREE.Line(g, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.scene.add(this.path);
  }

  // Poses the skeleton at `frame` and moves the camera along with the root.
  showFrame(motion, frame) {
    if (!motion || motion.nFrames === 0) return;
    const radius = 0.028;
    for (const b of this.bones) {
      motion.position(frame, b.parent, this._a);
      motion.position(frame, b.joint, this._b);
      const d = this._b.sub(this._a);
      const length = Math.max(d.length(), 1e-6);
      b.mesh.position.copy(this._a);
      b.mesh.quaternion.setFromUnitVectors(UP, d.divideScalar(length));
      b.mesh.scale.set(radius, length, radius);
    }
    this.joints.forEach((mesh, j) => motion.position(frame, j, mesh.position));
    this.material.color.set(segmentColor(motion.segmentAt(frame)));
    const root = motion.position(frame, 0, new THREE.Vector3());
    this.shadow.position.x = root.x;
    this.shadow.position.z = root.z;
    if (this.lastRoot) {  // follow the character on the ground plane
      const delta = new THREE.Vector3(root.x - this.lastRoot.x, 0, root.z - this.lastRoot.z);
      if (delta.length() < 1.0) {
        this.camera.position.add(delta);
        this.controls.target.add(delta);
      } else {  // a jump (scrubbing): re-centre
        this.controls.target.set(root.x, 0.9, root.z);
        this.camera.position.set(root.x + 2.2, 1.5, root.z + 3.0);
      }
    } else {
      this.controls.target.set(root.x, 0.9, root.z);
      this.camera.position.set(root.x + 2.2, 1.5, root.z + 3.0);
    }
    this.lastRoot = root;
  }

  render() {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }
}
