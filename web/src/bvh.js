// A BVH file dropped onto the page, as a motion document the player shows (the layout of
// /api/generate's answer): the hierarchy, every frame's joint positions by forward kinematics
// (any channel order; Bandai's 6 channels per joint and the CMU layout), the file's frame rate,
// metres chosen from the figure's height (BVH files do not state their unit), as `pcmdm render`
// does (src/render/bvh_input.cpp).

const AXES = { X: 0, Y: 1, Z: 2 };

function rotation(axis, degrees) {
  const a = (degrees * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  if (axis === 0) return [1, 0, 0, 0, c, -s, 0, s, c];
  if (axis === 1) return [c, 0, s, 0, 1, 0, -s, 0, c];
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

function mul(a, b) {
  const r = new Array(9);
  for (let i = 0; i < 3; ++i)
    for (let j = 0; j < 3; ++j) r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  return r;
}

const apply = (m, v) => [m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
  m[6] * v[0] + m[7] * v[1] + m[8] * v[2]];

export function guessMetresPerUnit(heightUnits) {
  const candidates = [0.001, 0.01, 0.0254, 0.0254 / 0.45, 1.0];
  if (!(heightUnits > 0) || !Number.isFinite(heightUnits)) return 0.01;
  let best = 0.01, bestDistance = Infinity;
  for (const c of candidates) {
    const d = Math.abs(Math.log((heightUnits * c) / 1.7));
    if (d < bestDistance) best = c, bestDistance = d;
  }
  return best;
}

// Throws an Error naming the line for malformed input.
export function parseBvh(text, name = 'motion.bvh') {
  const lines = text.split(/\r?\n/);
  let at = 0;
  const fail = (what) => { throw new Error(`${name}: line ${at}: ${what}`); };
  const next = () => {
    while (at < lines.length) {
      const t = lines[at++].trim();
      if (t) return t.split(/\s+/);
    }
    return null;
  };
  const joints = [];  // {name, parent, offset, channels: [{pos: bool, axis}], first}
  let channelCount = 0;
  let t = next();
  if (!t || t[0] !== 'HIERARCHY') fail('expected HIERARCHY');
  const stack = [];
  let pendingEnd = false;
  for (t = next(); t && t[0] !== 'MOTION'; t = next()) {
    if (t[0] === 'ROOT' || t[0] === 'JOINT') {
      if (joints.length >= 1024) fail('more than 1024 joints');
      joints.push({ name: t.slice(1).join(' '), parent: stack.length ? stack[stack.length - 1] : -1,
        offset: [0, 0, 0], channels: [], first: channelCount });
      pendingEnd = false;
    } else if (t[0] === 'End') {
      pendingEnd = true;
    } else if (t[0] === '{') {
      stack.push(pendingEnd ? -2 : joints.length - 1);
    } else if (t[0] === '}') {
      if (!stack.length) fail('unbalanced }');
      stack.pop();
      pendingEnd = false;
    } else if (t[0] === 'OFFSET') {
      const v = t.slice(1, 4).map(Number);
      if (v.length !== 3 || v.some((x) => !Number.isFinite(x))) fail('OFFSET needs 3 numbers');
      if (stack[stack.length - 1] >= 0) joints[stack[stack.length - 1]].offset = v;
    } else if (t[0] === 'CHANNELS') {
      const j = joints[joints.length - 1];
      const n = parseInt(t[1], 10);
      if (!j || !(n >= 0) || t.length !== n + 2) fail('CHANNELS count does not match');
      for (const c of t.slice(2)) {
        const axis = AXES[c[0].toUpperCase()];
        if (axis === undefined || !/^[XYZ](position|rotation)$/i.test(c)) fail(`unknown channel ${c}`);
        j.channels.push({ pos: /position/i.test(c), axis });
      }
      channelCount += n;
    } else {
      fail(`unexpected '${t[0]}'`);
    }
  }
  if (!t) fail('no MOTION section');
  if (!joints.length) fail('no joints');
  const frames = next();
  if (!frames || frames[0] !== 'Frames:') fail('expected "Frames: N"');
  const nFrames = parseInt(frames[1], 10);
  const ft = next();
  if (!ft || ft[0] !== 'Frame' || ft[1] !== 'Time:') fail('expected "Frame Time: seconds"');
  const frameTime = parseFloat(ft[2]);
  if (!(nFrames >= 1) || !(frameTime > 0)) fail('bad frame count or frame time');
  let fps = 1 / frameTime;
  if (Math.abs(fps - Math.round(fps)) < 1e-4 * fps) fps = Math.round(fps);

  const J = joints.length;
  let rootMoves = false;  // Bandai's joint_Root: all-zero channels, one child (not drawn, as pcmdm render)
  const positions = new Float64Array(nFrames * J * 3);
  const global = new Array(J);
  for (let f = 0; f < nFrames; ++f) {
    const v = next();
    if (!v || v.length !== channelCount) fail(`frame ${f + 1}: expected ${channelCount} values`);
    const values = v.map(Number);
    if (values.some((x) => !Number.isFinite(x))) fail(`frame ${f + 1}: not a number`);
    for (let k = 0; k < joints[0].channels.length; ++k) if (values[k] !== 0) rootMoves = true;
    for (let j = 0; j < J; ++j) {
      const joint = joints[j];
      let translation = joint.offset.slice();
      let r = [1, 0, 0, 0, 1, 0, 0, 0, 1];
      joint.channels.forEach((c, k) => {
        const value = values[joint.first + k];
        if (c.pos) translation[c.axis] = value;
        else r = mul(r, rotation(c.axis, value));
      });
      if (joint.parent >= 0) {
        const p = global[joint.parent];
        const o = apply(p.r, translation);
        translation = [p.t[0] + o[0], p.t[1] + o[1], p.t[2] + o[2]];
        r = mul(p.r, r);
      }
      global[j] = { r, t: translation };
      positions.set(translation, (f * J + j) * 3);
    }
  }
  const children = joints.filter((j) => j.parent === 0).length;
  const drop = !rootMoves && J > 1 && children === 1 && joints[0].offset.every((v) => v === 0) ? 1 : 0;
  // Units from the first frame's height.
  let lo = Infinity, hi = -Infinity;
  for (let j = 0; j < J; ++j) lo = Math.min(lo, positions[j * 3 + 1]), hi = Math.max(hi, positions[j * 3 + 1]);
  const metres = guessMetresPerUnit(hi - lo);
  const out = [];
  for (let f = 0; f < nFrames; ++f) {
    const frame = [];
    for (let j = drop; j < J; ++j) {
      const k = (f * J + j) * 3;
      frame.push([positions[k] * metres, positions[k + 1] * metres, positions[k + 2] * metres]);
    }
    out.push(frame);
  }
  const kept = joints.slice(drop);
  return {
    fps, n_frames: nFrames, n_joints: J - drop, joint_names: kept.map((j) => j.name),
    parents: kept.map((j) => (j.parent - drop >= 0 ? j.parent - drop : -1)),
    segments: [{ text: name, first_frame: 0, n_frames: nFrames }], joints: out, metres_per_unit: metres,
  };
}
