// A glTF 2.0 binary (.glb) as the viewer's motion document, through three.js's own GLTFLoader and
// AnimationMixer: the file's first animation is played frame by frame and every joint node's world
// position read back, so what is shown is what any three.js app would play from the file.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

// The joints are the skin's joints (pcmdm writes one skin over the skeleton); the frame rate comes
// from the animation's key times. Throws an Error naming the file for what it cannot play.
export async function parseGlb(buffer, name = 'motion.glb') {
  const gltf = await new GLTFLoader().parseAsync(buffer, '');
  const fail = (what) => { throw new Error(`${name}: ${what}`); };
  if (!gltf.animations.length) fail('no animation');
  let skeleton = null;
  gltf.scene.traverse((o) => { if (!skeleton && o.isSkinnedMesh) skeleton = o.skeleton; });
  if (!skeleton) fail('no skin (a skeleton to play)');
  const bones = skeleton.bones;
  const clip = gltf.animations[0];
  const times = clip.tracks.reduce((longest, t) => (t.times.length > longest.length ? t.times : longest), []);
  if (times.length < 1) fail('the animation has no keys');
  const nFrames = times.length;
  let fps = nFrames > 1 ? (nFrames - 1) / (times[nFrames - 1] - times[0]) : 30;
  if (Math.abs(fps - Math.round(fps)) < 1e-3 * fps) fps = Math.round(fps);
  const parents = bones.map((b) => bones.indexOf(b.parent));

  const mixer = new THREE.AnimationMixer(gltf.scene);
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce, 1);  // a looping action wraps the last key's time back to 0
  action.clampWhenFinished = true;
  action.play();
  const p = new THREE.Vector3();
  const frames = [];
  for (let f = 0; f < nFrames; ++f) {
    mixer.setTime(times[f]);
    gltf.scene.updateMatrixWorld(true);
    frames.push(bones.map((b) => b.getWorldPosition(p).toArray()));
  }
  return {
    fps, n_frames: nFrames, n_joints: bones.length, joint_names: bones.map((b) => b.name), parents,
    segments: [{ text: name, first_frame: 0, n_frames: nFrames }], joints: frames, metres_per_unit: 1,
  };
}
