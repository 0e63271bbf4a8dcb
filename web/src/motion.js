// The motion being played: joints [T, J, 3] (metres, Y-up) as one Float32Array, its skeleton and
// segments. Appends replace frames from `joints_from` on (a revision may change the last frames).

export const PALETTE = ['#4e9cf5', '#f5a623', '#50c878', '#e85d75', '#b07cf5', '#3cc8c8', '#f5d547', '#ff8c5a'];
const round4 = (v) => Math.round(v * 1e4) / 1e4;
export const segmentColor = (i) => PALETTE[i % PALETTE.length];

export class Motion {
  constructor(doc) {
    this.fps = doc.fps;
    this.jointNames = doc.joint_names;
    this.parents = doc.parents;
    this.nJoints = doc.n_joints;
    this.segments = doc.segments;
    this.nFrames = 0;
    this.joints = new Float32Array(0);
    this.merge(doc);
  }

  // doc: a session document whose "joints" start at frame doc.joints_from (0 when absent).
  merge(doc) {
    const from = doc.joints_from || 0;
    const J = this.nJoints;
    const next = new Float32Array(doc.n_frames * J * 3);
    next.set(this.joints.subarray(0, Math.min(from, this.nFrames) * J * 3));
    let k = from * J * 3;
    for (const frame of doc.joints) for (const p of frame) next[k++] = p[0], next[k++] = p[1], next[k++] = p[2];
    this.joints = next;
    this.nFrames = doc.n_frames;
    this.segments = doc.segments;
  }

  position(frame, joint, out) {
    const k = (frame * this.nJoints + joint) * 3;
    out.set(this.joints[k], this.joints[k + 1], this.joints[k + 2]);
    return out;
  }

  segmentAt(frame) {
    for (let i = this.segments.length - 1; i >= 0; --i) if (frame >= this.segments[i].first_frame) return i;
    return 0;
  }

  // What "Joints (JSON)" downloads: the same layout the API returns.
  toJSON() {
    const joints = [];
    for (let t = 0; t < this.nFrames; ++t) {
      const frame = [];
      for (let j = 0; j < this.nJoints; ++j) {
        const k = (t * this.nJoints + j) * 3;
        frame.push([round4(this.joints[k]), round4(this.joints[k + 1]), round4(this.joints[k + 2])]);
      }
      joints.push(frame);
    }
    return { fps: this.fps, n_frames: this.nFrames, n_joints: this.nJoints, joint_names: this.jointNames,
      parents: this.parents, segments: this.segments, joints };
  }
}
