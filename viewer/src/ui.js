// The page's overlay: time and base attitude readout, labels, warnings and
// the controls (play/pause, time slider, speed, reset view, stick figure).

const CSS = `
#sa-panel{position:fixed;left:10px;bottom:10px;right:10px;display:flex;gap:10px;align-items:center;
  background:rgba(16,20,28,.85);padding:8px 10px;border-radius:6px}
#sa-panel button,#sa-panel select{background:#263042;color:#e6e6e6;border:1px solid #3a4658;border-radius:4px;padding:3px 8px}
#sa-slider{flex:1}
#sa-info{position:fixed;left:10px;top:10px;background:rgba(16,20,28,.85);padding:8px 10px;border-radius:6px;
  font-variant-numeric:tabular-nums;white-space:pre;line-height:1.4}
#sa-warn{position:fixed;right:10px;top:10px;max-width:45%;background:rgba(80,60,0,.9);color:#ffe9a8;
  padding:6px 10px;border-radius:6px;font-size:12px}
.sa-label{position:fixed;transform:translate(-50%,-130%);padding:2px 8px;border-radius:4px;font-weight:600;
  pointer-events:none;white-space:nowrap}
`;

const DEG = 180 / Math.PI;

function el(tag, attrs, parent) {
  const e = document.createElement(tag);
  Object.assign(e, attrs);
  if (parent) parent.appendChild(e);
  return e;
}

export function buildUi({ scene, panels, t0, t1, state, onSeek, onReset, onSticks, sticksVisible }) {
  el('style', { textContent: CSS }, document.head);
  const info = el('div', { id: 'sa-info' }, document.body);
  if (scene.warnings.length) {
    const w = el('div', { id: 'sa-warn' }, document.body);
    for (const m of scene.warnings) el('div', { textContent: 'warning: ' + m, className: 'sa-warning' }, w);
  }
  const panel = el('div', { id: 'sa-panel' }, document.body);
  const play = el('button', { id: 'sa-play', textContent: 'Pause' }, panel);
  const slider = el('input', { id: 'sa-slider', type: 'range', min: 0, max: 1000, step: 1, value: 0 }, panel);
  const speed = el('select', { id: 'sa-speed', title: 'playback speed (simulated seconds per second)' }, panel);
  const duration = t1 - t0;
  // Default speed: a run plays in about 10 s.
  const choices = [0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50, 100];
  const auto = choices.reduce((b, c) => (Math.abs(Math.log(c * 10 / Math.max(duration, 1e-6))) < Math.abs(Math.log(b * 10 / Math.max(duration, 1e-6))) ? c : b), 1);
  state.speed = auto;
  for (const c of choices) el('option', { value: c, textContent: c + '×', selected: c === auto }, speed);
  const reset = el('button', { id: 'sa-reset', textContent: 'Reset view' }, panel);
  const sticksLabel = el('label', { textContent: ' sticks' }, panel);
  const sticks = el('input', { id: 'sa-sticks', type: 'checkbox', checked: sticksVisible }, null);
  sticksLabel.prepend(sticks);

  play.onclick = () => { state.playing = !state.playing; update(); };
  slider.oninput = () => {
    state.playing = false;
    onSeek(t0 + (slider.value / 1000) * duration);
    update();
  };
  speed.onchange = () => { state.speed = Number(speed.value); };
  reset.onclick = onReset;
  sticks.onchange = () => onSticks(sticks.checked);

  const labels = panels.map((r) => el('div', {
    className: 'sa-label', textContent: r.label,
    style: `background:#${r.color.toString(16).padStart(6, '0')};color:#10141c`,
  }, document.body));

  function update() {
    play.textContent = state.playing ? 'Pause' : 'Play';
    if (duration > 0 && document.activeElement !== slider) slider.value = Math.round(((state.t - t0) / duration) * 1000);
    const lines = [`${scene.title}   t = ${state.t.toFixed(3)} s / ${t1.toFixed(3)} s`];
    if (scene.exaggeration !== 1) lines.push(`base rotation shown ×${scene.exaggeration} (readout true)`);
    if (scene.translationExaggeration !== 1) lines.push(`base translation shown ×${scene.translationExaggeration} (readout true)`);
    lines.push('base attitude (deg)              roll     pitch       yaw');
    // Three decimals; a small non-zero value in exponent form.
    const num = (x) => (x !== 0 && Math.abs(x) < 5e-4 ? x.toExponential(1) : x.toFixed(3)).padStart(9);
    const f = (x) => num(x * DEG);
    const mm = (x) => num(x * 1000);
    const defl = [];
    for (const p of panels) {
      const a = p.main;
      if (!a.rpy) continue;
      const k = (a.index || 0) * 3;
      lines.push(`${p.label.padEnd(28).slice(0, 28)} ${f(a.rpy[k])} ${f(a.rpy[k + 1])} ${f(a.rpy[k + 2])}`);
      if (a.deflection) {
        const d = a.deflection.subarray((a.index || 0) * 6, (a.index || 0) * 6 + 6);
        defl.push(`${p.label.padEnd(18).slice(0, 18)} ${mm(d[0])} ${mm(d[1])} ${mm(d[2])} ${f(d[3])} ${f(d[4])} ${f(d[5])}`);
      }
    }
    if (defl.length) {
      lines.push('base deflection from rest (rest frame)');
      lines.push('                        x mm      y mm      z mm    rx deg    ry deg    rz deg');
      lines.push(...defl);
    }
    info.textContent = lines.join('\n');
  }

  function placeLabel(run, x, y) {
    const l = labels[panels.indexOf(run)];
    l.style.left = x + 'px';
    l.style.top = y + 'px';
  }

  update();
  return { update, placeLabel };
}
