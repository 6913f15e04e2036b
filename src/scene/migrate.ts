/**
 * Ordered migrations: `steps[v]` turns a version-v document (as parsed JSON)
 * into version v+1. Version 1 is the first format, so there are none yet;
 * a new format version adds one step here and never edits an old one.
 */
type Json = Record<string, unknown>;

const steps: Readonly<Record<number, (doc: Json) => Json>> = {};

/** Runs every step from `fromVersion` up to the current version. */
export function migrate(doc: Json, fromVersion: number): Json {
  let out = doc;
  for (let v = fromVersion; steps[v]; v++) out = steps[v]!(out);
  return out;
}
