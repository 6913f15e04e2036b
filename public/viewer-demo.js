// The host page's own script: an external file, so the page works under `script-src 'self'`.
const first = document.getElementById('first');
const second = document.getElementById('second');
const lazy = document.getElementById('lazy');

document.getElementById('spin').addEventListener('change', (e) => { first.autoRotate = e.target.checked; });

for (const [input, output, ids] of [['ball', 'ball-value', ['n3']], ['bars', 'bars-value', ['n5', 'n6', 'n7']]]) {
  const slider = document.getElementById(input);
  slider.addEventListener('input', () => {
    const v = Number(slider.value);
    for (const id of ids) second.setValue(id, 'radius', v);
    document.getElementById(output).textContent = v.toFixed(2);
  });
}

for (const v of [first, second, lazy]) {
  v.addEventListener('error', (e) => console.warn(`${v.id}: ${e.detail.type}: ${e.detail.message}`));
}
lazy.addEventListener('load', () => { document.getElementById('lazy-state').textContent = 'yes'; });

// How many pipelines the page built for its viewers (the element module exports viewerStats).
async function showStats() {
  const { viewerStats } = await import('/viewer/isoform-viewer.js');
  const s = await viewerStats();
  document.getElementById('stats').textContent = `${s.viewers} viewers, ${s.pipelines} pipeline${s.pipelines === 1 ? '' : 's'} built`;
}
Promise.all([first, second].map((v) => new Promise((done) => (v.isLoaded ? done() : v.addEventListener('load', done, { once: true }))))).then(showStats);
lazy.addEventListener('load', showStats);
