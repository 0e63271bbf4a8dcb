// The timeline under the view (one block per segment, coloured per prompt, a playhead, click or
// drag to scrub) and the segment list beside it.
import { segmentColor } from './motion.js';

export class Timeline {
  constructor(element, list, onScrub) {
    this.element = element;
    this.blocks = element.querySelector('#segments');
    this.playhead = element.querySelector('#playhead');
    this.list = list;
    this.onScrub = onScrub;
    this.total = 0;
    this.pendingFrames = 0;
    let dragging = false;
    const scrub = (e) => {
      const r = this.element.getBoundingClientRect();
      const x = Math.min(Math.max((e.clientX - r.left) / r.width, 0), 1);
      if (this.total > 0) this.onScrub(Math.min(this.total - 1, Math.floor(x * this.visibleFrames())));
    };
    element.addEventListener('pointerdown', (e) => { dragging = true; element.setPointerCapture(e.pointerId); scrub(e); });
    element.addEventListener('pointermove', (e) => { if (dragging) scrub(e); });
    element.addEventListener('pointerup', () => { dragging = false; });
  }

  visibleFrames() { return this.total + this.pendingFrames; }

  // segments: [{text, first_frame, n_frames}]; pending: {text, n_frames} being generated, or null.
  update(segments, total, pending, onSelect) {
    this.total = total;
    this.pendingFrames = pending ? pending.n_frames : 0;
    const all = this.visibleFrames() || 1;
    this.blocks.replaceChildren();
    this.list.replaceChildren();
    segments.forEach((s, i) => {
      const block = document.createElement('div');
      block.style.width = `${(100 * s.n_frames) / all}%`;
      block.style.background = segmentColor(i);
      block.textContent = s.text;
      block.title = `${i + 1}. ${s.text} (${(s.n_frames / 30).toFixed(1)} s)`;
      this.blocks.append(block);

      const item = document.createElement('li');
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = segmentColor(i);
      const text = document.createElement('span');
      text.textContent = s.text;
      const len = document.createElement('span');
      len.className = 'len';
      len.textContent = `${s.seconds.toFixed(1)} s`;
      item.append(swatch, text, len);
      item.addEventListener('click', () => onSelect(s.first_frame));
      this.list.append(item);
    });
    if (pending) {
      const block = document.createElement('div');
      block.className = 'pending';
      block.style.width = `${(100 * pending.n_frames) / all}%`;
      block.textContent = `${pending.text}…`;
      this.blocks.append(block);
    }
  }

  showFrame(frame, segmentIndex) {
    const all = this.visibleFrames() || 1;
    this.playhead.style.left = `${(100 * frame) / all}%`;
    [...this.list.children].forEach((li, i) => li.classList.toggle('current', i === segmentIndex));
  }
}
