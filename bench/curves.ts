/**
 * The bench's part for paths (BENCH=curves): frames of a curve (a straight
 * path zigzagging up a helix) of 8, 64 and 255 segments, beside the same
 * tube as a union of capsules (one a segment: the catalogue's exact segment
 * distance, the union pruned by region), and a circle swept along the same
 * 64-segment path, in the offscreen raymarcher at 160 x 120 (shadows and
 * occlusion off); and the path's layout on the CPU (Node), which every
 * point drag pays.
 */
import { pathBlock, pathSegments, framePath, type V3 } from '../src/ops/curvePath.ts';
import { CURRENT_VERSION, validateDocument, type SceneDocument } from '../src/scene/index.ts';
import { documentFrameMs, type TimingPage } from './shaderTiming.ts';

const ms = (x: number) => `${x.toFixed(x < 1 ? 3 : 1)} ms`;
const T = { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 };

function helix(segments: number): V3[] {
  return Array.from({ length: segments + 1 }, (_, i) => {
    const a = (i / 16) * 2 * Math.PI;
    return [0.5 * Math.cos(a), -0.6 + (1.2 * i) / segments, 0.5 * Math.sin(a)];
  });
}

function scene(children: Record<string, unknown>[]): SceneDocument {
  const r = validateDocument({
    format: 'isoform-scene', version: CURRENT_VERSION,
    root: { id: 'root', kind: 'union', name: 'root', transform: T, material: { color: [1, 1, 1] }, params: {}, modifiers: [], children: children.map((c, i) => ({
      id: `n${i}`, name: `n${i}`, transform: T, material: { color: [0.8, 0.6, 0.4] }, modifiers: [], children: [], ...c,
    })) },
    camera: { position: [0, 0.3, 3.2], target: [0, 0, 0], fov: 45 },
    render: { shadows: false, ambientOcclusion: false },
  });
  if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
  return r.doc;
}

const frame = documentFrameMs;

export async function benchCurves(tp: TimingPage): Promise<void> {
  console.log('\ncurves (Chromium offscreen, 160x120, best of 2 medians of 5 frames): a straight path up a helix, as one curve and as a union of capsules');
  const best = async (doc: SceneDocument) => Math.min(await frame(tp, doc), await frame(tp, doc));
  for (const n of [8, 64, 255]) {
    const points = helix(n);
    const curve = await best(scene([{ kind: 'curve', params: { points, mode: 'polyline', closed: false, radius: 0.04 } }]));
    const capsules = await best(scene(points.slice(0, -1).map((a, i) => ({ kind: 'capsule', params: { a, b: points[i + 1], radius: 0.04 } }))));
    console.log(`  ${String(n).padStart(3)} segments: curve ${ms(curve)}, capsules ${ms(capsules)} (curve / capsules ${(curve / capsules).toFixed(2)})`);
  }
  const path = helix(64);
  const swept = await best(scene([{ kind: 'circle', params: { radius: 0.04 }, modifiers: [{ kind: 'sweep', params: { points: path, mode: 'polyline', closed: false, twist: 0, up: [0, 1, 0], frame: 'up' } }] }]));
  const tube = await best(scene([{ kind: 'curve', params: { points: path, mode: 'polyline', closed: false, radius: 0.04 } }]));
  console.log(`  a circle swept along the 64: ${ms(swept)} (${(swept / tube).toFixed(2)}x the curve's tube)`);
  const times: number[] = [];
  for (let i = 0; i < 9; i++) {
    const pts = helix(255).map((q) => [q[0] + i * 1e-3, q[1], q[2]] as V3);
    const t0 = performance.now();
    pathBlock(framePath(pathSegments(pts, 'smooth', false), [0, 1, 0], false), 0, 0, false);
    times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  console.log(`  layout of 256 smooth points with frames on the CPU (Node, median of 9): ${ms(times[4]!)}`);
}
