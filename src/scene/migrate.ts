/**
 * Ordered migrations: `steps[v]` turns a version-v document (as parsed JSON)
 * into version v+1. A new format version adds one step here and never edits
 * an old one.
 */
type Json = Record<string, unknown>;
export type MigrationSteps = Readonly<Record<number, (doc: Json) => Json>>;

const steps: MigrationSteps = {
  // Version 2 added the optional `hidden` flag on nodes: a version-1 node is shown, which is what its absence means.
  1: (doc) => doc,
  // Version 3 added render settings (shadows, occlusion, exposure, fog) and the camera's projection;
  // a file without them gets the defaults, which draw as version 2 did apart from the occlusion.
  2: (doc) => doc,
  // Version 4 measures the hit threshold in pixels instead of a fraction of the distance travelled
  // (a pixel of a 45 degree view 600 pixels high is 0.00138 of its distance), and added materials'
  // roughness and metalness and the environment, which take their defaults when absent.
  3: (doc) => {
    const render = doc.render as Json | undefined;
    if (!render || typeof render.hitEpsilon !== 'number') return doc;
    const pixels = Math.min(4, Math.max(0.01, Number((render.hitEpsilon / PIXEL_PER_DISTANCE).toPrecision(3))));
    return { ...doc, render: { ...render, hitEpsilon: pixels } };
  },
};

/** A pixel's footprint per unit of distance in a 45 degree view 600 pixels high: 2 tan(22.5 degrees) / 600. */
const PIXEL_PER_DISTANCE = (2 * Math.tan(Math.PI / 8)) / 600;

/**
 * Runs every step from `fromVersion` up to the version the steps end at, in
 * order, and sets `version` after each; `table` is for tests.
 */
export function migrate(doc: Json, fromVersion: number, table: MigrationSteps = steps): Json {
  let out = doc;
  for (let v = fromVersion; table[v]; v++) out = { ...table[v]!(out), version: v + 1 };
  return out;
}
