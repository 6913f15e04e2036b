import { IcosahedronGeometry, BufferAttribute, BufferGeometry, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { weld, WindingTree } from './src/import/index.ts';
const g = new IcosahedronGeometry(1, 223);
const p = new Float32Array(g.getAttribute('position').array);
for (let i = 0; i < p.length; i += 3) { const x = p[i], y = p[i + 1], z = p[i + 2]; const s = 1 + 0.04 * Math.sin(9 * x) * Math.sin(7 * y + 1) * Math.sin(8 * z + 2) + 0.004 * Math.sin(97 * x + 31 * y) * Math.cos(89 * z); p[i] *= s; p[i + 1] *= s; p[i + 2] *= s; }
let t = performance.now();
const m = weld(p); console.log('weld', (performance.now() - t).toFixed(0), m.indices.length / 3); t = performance.now();
const geo = new BufferGeometry(); geo.setAttribute('position', new BufferAttribute(m.positions, 3)); geo.setIndex(new BufferAttribute(m.indices, 1));
const bvh = new MeshBVH(geo, { targetLeafSize: 8 }); console.log('bvh', (performance.now() - t).toFixed(0)); t = performance.now();
const w = new WindingTree(bvh, m.positions, geo.index!.array as Uint32Array); console.log('tree', (performance.now() - t).toFixed(0)); t = performance.now();
const N = 50000; const pts: number[] = []; for (let i = 0; i < N; i++) { const r = 1 + (Math.random() - 0.5) * 0.1; const th = Math.random() * 6.28, ph = Math.acos(2 * Math.random() - 1); pts.push(r * Math.sin(ph) * Math.cos(th), r * Math.sin(ph) * Math.sin(th), r * Math.cos(ph)); }
let s = 0; for (let i = 0; i < N; i++) s += w.at(pts[i * 3], pts[i * 3 + 1], pts[i * 3 + 2]); console.log('winding per query us', ((performance.now() - t) / N * 1000).toFixed(1)); t = performance.now();
const at = new Vector3(), hit = { point: new Vector3(), distance: 0, faceIndex: 0 };
for (let i = 0; i < N; i++) { at.set(pts[i * 3], pts[i * 3 + 1], pts[i * 3 + 2]); bvh.closestPointToPoint(at, hit as never, 0, 0.1); } console.log('closest per query us', ((performance.now() - t) / N * 1000).toFixed(1));
