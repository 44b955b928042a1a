// The three.js scene: a floor grid, the 22-joint body as capsule limbs whose lengths follow the
// streamed joints, markers at the input device poses, and the server's head joint.

import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

/** SMPL's head joint: the server anchors the body to it (docs/model-contract.md). */
const HEAD_JOINT = 15;
const LIMB_RADIUS = 0.035;

export class AvatarScene {
  /** @param {HTMLElement} container */
  constructor(container) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setSize(container.clientWidth, container.clientHeight);
    this.renderer.xr.enabled = true;
    this.renderer.xr.setReferenceSpaceType("local-floor");
    container.append(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x15181d);
    this.scene.add(new THREE.HemisphereLight(0xddeeff, 0x202020, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(2, 4, 1);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(10, 20, 0x4a5563, 0x2a313a);
    this.scene.add(grid);

    this.camera = new THREE.PerspectiveCamera(50, container.clientWidth / container.clientHeight, 0.05, 50);
    // The users face -z (OpenXR): look at them from the front.
    this.camera.position.set(1.6, 1.5, -3.0);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 1.0, 0);
    this.controls.update();

    /** The body: in XR a mirror image in front of the user, otherwise where it stands. */
    this.avatar = new THREE.Group();
    this.avatar.matrixAutoUpdate = false;
    this.scene.add(this.avatar);
    const skin = new THREE.MeshStandardMaterial({ color: 0x8fb3d9, roughness: 0.6 });
    const jointSkin = new THREE.MeshStandardMaterial({ color: 0xd9e4f0, roughness: 0.5 });
    /** @type {THREE.Mesh[]} */
    this.jointMeshes = [];
    /** @type {Array<{mesh: THREE.Mesh, child: number, parent: number}>} */
    this.limbs = [];
    this.skin = skin;
    this.jointSkin = jointSkin;
    this.avatar.visible = false;

    const marker = (/** @type {number} */ color, /** @type {THREE.BufferGeometry} */ geometry) => {
      const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color, roughness: 0.4 }));
      mesh.visible = false;
      this.scene.add(mesh);
      return mesh;
    };
    this.devices = {
      head: marker(0xf6ad55, new THREE.BoxGeometry(0.18, 0.1, 0.1)),
      left_hand: marker(0x68d391, new THREE.ConeGeometry(0.03, 0.12, 12).rotateX(-Math.PI / 2)),
      right_hand: marker(0xfc8181, new THREE.ConeGeometry(0.03, 0.12, 12).rotateX(-Math.PI / 2)),
    };
    /** The head joint as the server placed it (it anchors the body to the headset). */
    this.predictedHead = new THREE.Mesh(
      new THREE.SphereGeometry(0.06, 16, 12),
      new THREE.MeshStandardMaterial({ color: 0xf6e05e, transparent: true, opacity: 0.55 }),
    );
    this.predictedHead.visible = false;
    this.avatar.add(this.predictedHead);

    window.addEventListener("resize", () => this.resize(container));
  }

  /** @param {HTMLElement} container */
  resize(container) {
    this.camera.aspect = container.clientWidth / container.clientHeight;
    this.camera.updateProjectionMatrix();
    this.renderer.setSize(container.clientWidth, container.clientHeight);
  }

  /** Builds the limbs from the model's skeleton (`ModelInfo.body.parents`). @param {number[]} parents */
  setSkeleton(parents) {
    for (const mesh of this.jointMeshes) this.avatar.remove(mesh);
    for (const limb of this.limbs) this.avatar.remove(limb.mesh);
    const jointGeometry = new THREE.SphereGeometry(LIMB_RADIUS * 1.15, 16, 12);
    // A unit-length cylinder along y, scaled to each bone's length every pose; the joint
    // spheres round off its ends into a capsule.
    const limbGeometry = new THREE.CylinderGeometry(LIMB_RADIUS, LIMB_RADIUS, 1, 14).translate(0, 0.5, 0);
    this.jointMeshes = parents.map(() => {
      const mesh = new THREE.Mesh(jointGeometry, this.jointSkin);
      this.avatar.add(mesh);
      return mesh;
    });
    this.limbs = parents.flatMap((parent, child) => {
      if (parent < 0) return [];
      const mesh = new THREE.Mesh(limbGeometry, this.skin);
      this.avatar.add(mesh);
      return [{ mesh, child, parent }];
    });
  }

  /** @param {number[][]} joints 22 x [x, y, z], metres, y up */
  setJoints(joints) {
    if (this.jointMeshes.length !== joints.length) return;
    this.avatar.visible = true;
    joints.forEach((p, i) => this.jointMeshes[i].position.set(p[0], p[1], p[2]));
    const up = new THREE.Vector3(0, 1, 0);
    const direction = new THREE.Vector3();
    for (const { mesh, child, parent } of this.limbs) {
      const from = this.jointMeshes[parent].position;
      direction.subVectors(this.jointMeshes[child].position, from);
      const length = direction.length();
      mesh.position.copy(from);
      mesh.quaternion.setFromUnitVectors(up, direction.normalize());
      mesh.scale.set(1, Math.max(length, 1e-4), 1);
    }
    const head = joints[HEAD_JOINT];
    if (head) {
      this.predictedHead.position.set(head[0], head[1], head[2]);
      this.predictedHead.visible = true;
    }
  }

  /** @param {import("../src/types.js").Frame} frame the input the server was sent */
  setDevices(frame) {
    for (const name of /** @type {const} */ (["head", "left_hand", "right_hand"])) {
      const pose = frame[name];
      const mesh = this.devices[name];
      if (!pose || pose.tracked === false) continue;
      mesh.position.fromArray(pose.position);
      mesh.quaternion.fromArray(pose.orientation);
      mesh.visible = true;
    }
  }

  /**
   * Shows the body as a mirror image across a vertical plane `distance` metres in front of a
   * head pose (in XR the user would otherwise stand inside their own avatar); null: no mirror.
   * @param {{position: number[], orientation: number[]} | null} head
   * @param {number} [distance]
   */
  setMirror(head, distance = 1.2) {
    if (!head) {
      this.avatar.matrix.identity();
      return;
    }
    const q = new THREE.Quaternion().fromArray(head.orientation);
    const forward = new THREE.Vector3(0, 0, -1).applyQuaternion(q).setY(0).normalize();
    const point = new THREE.Vector3().fromArray(head.position).addScaledVector(forward, distance);
    // p' = p - 2 ((p - point) . n) n, as a matrix.
    const [x, , z] = forward.toArray();
    const d = point.dot(forward);
    this.avatar.matrix.set(
      1 - 2 * x * x, 0, -2 * x * z, 2 * d * x,
      0, 1, 0, 0,
      -2 * x * z, 0, 1 - 2 * z * z, 2 * d * z,
      0, 0, 0, 1,
    );
  }

  /** @param {(time: number, frame?: XRFrame) => void} [onFrame] */
  start(onFrame) {
    this.renderer.setAnimationLoop((time, frame) => {
      onFrame?.(time, frame);
      if (!this.renderer.xr.isPresenting) this.controls.update();
      this.renderer.render(this.scene, this.camera);
    });
  }
}
