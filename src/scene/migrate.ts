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
};

/**
 * Runs every step from `fromVersion` up to the version the steps end at, in
 * order, and sets `version` after each; `table` is for tests.
 */
export function migrate(doc: Json, fromVersion: number, table: MigrationSteps = steps): Json {
  let out = doc;
  for (let v = fromVersion; table[v]; v++) out = { ...table[v]!(out), version: v + 1 };
  return out;
}
