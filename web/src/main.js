// The pcmdm viewer: type the next action, the server generates it conditioned on the motion so
// far (a streaming session), and the player carries on through the new segment.
import * as api from './api.js';
import { parseBvh } from './bvh.js';
import { parseGlb } from './gltf.js';
import { Motion } from './motion.js';
import { SkeletonView } from './skeleton_view.js';
import { Timeline } from './timeline.js';

const $ = (id) => document.getElementById(id);

const state = {
  model: null,
  session: null,     // the session document (settings, id)
  motion: null,      // Motion
  events: null,      // EventSource
  frame: 0,          // fractional, advanced by the clock while playing
  playing: true,
  pending: null,     // {text, n_frames} while a segment is generated
};

// Read-only access to what is shown, for the browser test and the console.
window.pcmdmViewer = {
  description: () => $('session-info').textContent,
  frames: () => (state.motion ? state.motion.nFrames : 0),
  position: (frame, joint) => state.motion.position(frame, joint, { set(x, y, z) { this.xyz = [x, y, z]; } }).xyz,
};

const view = new SkeletonView($('scene'));
const timeline = new Timeline($('timeline'), $('segment-list'), (f) => seek(f));

function showError(message) {
  $('error').hidden = !message;
  $('error').textContent = message || '';
}

function showProgress(fraction, label) {
  $('progress').hidden = fraction === null;
  $('progress-bar').style.width = `${Math.round(100 * (fraction || 0))}%`;
  $('progress-label').textContent = label || '';
}

function seek(frame) {
  state.frame = frame;
  drawFrame();
}

const PAUSE_ICON = '<svg viewBox="0 0 16 16" width="14" height="14"><rect x="3" y="2" width="3.5" height="12" fill="currentColor"/><rect x="9.5" y="2" width="3.5" height="12" fill="currentColor"/></svg>';
const PLAY_ICON = '<svg viewBox="0 0 16 16" width="14" height="14"><path d="M4 2 L14 8 L4 14 Z" fill="currentColor"/></svg>';

function setPlaying(playing) {
  state.playing = playing;
  $('play-button').innerHTML = playing ? PAUSE_ICON : PLAY_ICON;
  $('play-button').setAttribute('aria-label', playing ? 'pause' : 'play');
}

function refreshTimeline() {
  const m = state.motion;
  timeline.update(m ? m.segments : [], m ? m.nFrames : 0, state.pending, seek);
  const has = m && m.nFrames > 0;
  for (const id of ['download-bvh', 'download-glb']) $(id).classList.toggle('disabled', !has || !state.session);
  $('download-json').disabled = !has;
  $('overlay-hint').hidden = has || state.pending !== null;
}

function drawFrame() {
  const m = state.motion;
  const total = m ? m.nFrames : 0;
  const f = Math.min(Math.floor(state.frame), Math.max(total - 1, 0));
  const counter = $('frame-counter');
  counter.dataset.frame = String(f);
  if (!m || total === 0) {
    counter.textContent = 'frame 0 / 0';
    return;
  }
  const s = m.segmentAt(f);
  view.showFrame(m, f);
  timeline.showFrame(f, s);
  counter.textContent = `frame ${f + 1} / ${total} · ${(f / m.fps).toFixed(2)} s · ${m.segments[s].text}`;
}

async function newSession() {
  if (state.events) state.events.close();
  const settings = { sampler: $('setting-sampler').value };
  const steps = parseInt($('setting-steps').value, 10);
  if (steps > 0) settings.steps = steps;
  const revise = parseInt($('setting-revise').value, 10);
  if (revise > 0) settings.revise_frames = revise;
  const seed = $('setting-seed').value;
  if (seed !== '') settings.seed = parseInt(seed, 10);
  const doc = await api.createSession(settings);
  state.session = doc;
  state.motion = new Motion(doc);
  state.frame = 0;
  view.setSkeleton(state.motion);
  view.setPath(state.motion);
  $('download-bvh').href = api.bvhUrl(doc.id);
  $('download-glb').href = api.glbUrl(doc.id);
  $('session-info').textContent = `session ${doc.id.slice(0, 8)} · ${doc.sampler} · ${doc.steps} steps · seed ${doc.seed}`;
  state.events = api.followEvents(doc.id, onEvent);
  refreshTimeline();
  drawFrame();
}

function onEvent(name, data) {
  if (name === 'queued') showProgress(0, data.jobs_ahead > 0 ? `waiting for ${data.jobs_ahead} other job(s)…` : 'starting…');
  if (name === 'progress') showProgress(data.step / data.total, `denoising step ${data.step} / ${data.total}`);
}

async function addPrompt(text, seconds) {
  if (!state.model) return showError('Not connected to the server; reload the page.');
  state.pending = { text, n_frames: Math.round(seconds * state.model.fps) };
  $('add-button').disabled = true;
  showError(null);
  showProgress(0, 'sending…');
  refreshTimeline();
  try {
    if (!state.session) await newSession();
    let doc;
    try {
      doc = await api.appendPrompt(state.session.id, text, seconds);
    } catch (e) {
      if (e.status !== 404) throw e;
      await newSession();  // the session expired while idle: start again from here
      showError('The previous session had expired; started a new one.');
      doc = await api.appendPrompt(state.session.id, text, seconds);
    }
    state.motion.merge(doc);
    view.setPath(state.motion);
    // How everyday words were read ("'stroll' read as 'walk' (a kind of walk)").
    $('notice').hidden = !doc.notices;
    $('notice').textContent = doc.notices ? doc.notices.join(' · ') : '';
    // Carry on playing a second before the new segment, to show the transition.
    const first = doc.segments[doc.segments.length - 1].first_frame;
    state.frame = Math.max(0, first - state.motion.fps);
    setPlaying(true);
    $('prompt-text').value = '';
  } catch (e) {
    showError(e.message);
  } finally {
    state.pending = null;
    $('add-button').disabled = false;
    showProgress(null);
    refreshTimeline();
    drawFrame();
  }
}

function download(name, text, type) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

function describeModel(m) {
  const arch = m.architecture === 'pcmdm' ? `PCMDM (past ${m.past_frames} frames)` : 'MDM';
  $('model-info').textContent =
    `${arch} · ${m.n_joints} joints · ${m.fps} fps · trained on ${m.min_seconds.toFixed(1)}–${m.max_seconds.toFixed(1)} s ` +
    `segments; longer prompts (up to ${m.limits.max_prompt_seconds} s) play as several windows`;
  const seconds = $('prompt-seconds');
  seconds.min = m.min_seconds.toFixed(2);
  seconds.max = String(m.limits.max_prompt_seconds);
  seconds.value = Math.min(2, m.max_seconds).toFixed(1);
  $('setting-steps').value = m.limits.default_steps;
  $('setting-steps').max = m.limits.max_steps;
  $('vocabulary').hidden = !m.vocabulary;
  if (m.vocabulary) $('vocabulary-words').textContent = `All words: ${m.vocabulary.join(' · ')}`;
  if (m.card) showModelCard(m.card);
}

// The model card (`pcmdm info`): what the model can be asked for, then what it is.
function showModelCard(card) {
  const text = card.text_encoder || {};
  const d = card.denoiser || {};
  const training = card.training || {};
  const rows = [
    ['actions', (text.actions || []).join(', ')],
    ['styles', (text.styles || []).join(', ')],
    ['other words', text.everyday_words ? `everyday words are ${text.everyday_words}` : ''],
    ['model', `${card.architecture} · latent ${d.latent_dim} · ${d.num_layers} layers · ${d.num_heads} heads · FF ${d.ff_dim}`],
    ['segments', `${card.segments.min_seconds.toFixed(1)}–${card.segments.max_seconds.toFixed(1)} s per window at ${card.fps} fps`],
    ['skeleton', `${card.skeleton.joints} joints, root ${card.skeleton.root}`],
    ['training', Object.entries(training).map(([k, v]) => `${k} ${v}`).join(', ')],
    ['licence', card.licence],
  ];
  const dl = $('model-card');
  dl.replaceChildren();
  for (const [key, value] of rows) {
    if (!value) continue;
    const dt = document.createElement('dt');
    dt.textContent = key;
    const dd = document.createElement('dd');
    dd.textContent = value;
    dl.append(dt, dd);
  }
}

// A BVH or glTF (.glb) file dropped onto the page replaces what is shown; Add (or New session)
// goes back to generating.
async function showDroppedFile(file) {
  try {
    const doc = /\.glb$/i.test(file.name) ? await parseGlb(await file.arrayBuffer(), file.name)
      : parseBvh(await file.text(), file.name);
    if (state.events) state.events.close();
    state.session = null;
    state.events = null;
    for (const id of ['download-bvh', 'download-glb']) {
      $(id).classList.add('disabled');
      $(id).removeAttribute('href');
    }
    state.motion = new Motion(doc);
    state.frame = 0;
    view.setSkeleton(state.motion);
    view.setPath(state.motion);
    $('session-info').textContent = `viewing ${file.name} (${doc.n_joints} joints, ${doc.fps} fps, 1 unit = ${doc.metres_per_unit} m)`;
    showError(null);
    setPlaying(true);
    refreshTimeline();
    drawFrame();
  } catch (e) {
    showError(e.message);
  }
}

function wireDrop() {
  const hint = $('drop-hint');
  window.addEventListener('dragover', (e) => { e.preventDefault(); hint.hidden = false; });
  window.addEventListener('dragleave', (e) => { if (!e.relatedTarget) hint.hidden = true; });
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    hint.hidden = true;
    const file = e.dataTransfer && e.dataTransfer.files[0];
    if (file) showDroppedFile(file);
  });
}

function wireControls() {
  wireDrop();
  $('prompt-form').addEventListener('submit', (e) => {
    e.preventDefault();
    const text = $('prompt-text').value.trim();
    const seconds = parseFloat($('prompt-seconds').value);
    if (text) addPrompt(text, seconds);
  });
  $('play-button').addEventListener('click', () => setPlaying(!state.playing));
  $('new-session').addEventListener('click', () => newSession().catch((e) => showError(e.message)));
  $('download-json').addEventListener('click', () => {
    if (state.motion) download(`pcmdm-${state.session ? state.session.id.slice(0, 8) : 'file'}.json`, JSON.stringify(state.motion.toJSON()),
      'application/json');
  });
  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
    if (e.code === 'Space') { e.preventDefault(); setPlaying(!state.playing); }
    if (e.code === 'ArrowRight') { setPlaying(false); seek(Math.floor(state.frame) + 1); }
    if (e.code === 'ArrowLeft') { setPlaying(false); seek(Math.max(0, Math.floor(state.frame) - 1)); }
  });
}

let last = performance.now();
function tick(now) {
  const dt = Math.min((now - last) / 1000, 0.1);
  last = now;
  const m = state.motion;
  if (state.playing && m && m.nFrames > 0) {
    state.frame += dt * m.fps;
    if (state.frame >= m.nFrames) state.frame = 0;  // loop
    drawFrame();
  }
  view.render();
  requestAnimationFrame(tick);
}

async function start() {
  wireControls();
  setPlaying(true);
  requestAnimationFrame(tick);
  try {
    state.model = await api.getModel();
    describeModel(state.model);
    await newSession();
    document.body.dataset.ready = 'true';
  } catch (e) {
    showError(e.message);
  }
}

start();
