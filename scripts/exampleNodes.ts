/**
 * The node builder the gallery examples share (examples.ts, examplesOwn.ts):
 * a scene node in the file form, with ids numbered from `resetSerial`.
 */
export type Json = Record<string, unknown>;
/** A number, or an expression over the document's parameters (format version 6). */
export type Num = number | { expr: string };

export interface NodeOptions {
  name?: string;
  at?: Num[];
  rot?: Num[];
  scale?: Num;
  color?: Num[];
  /** Roughness and metalness, when not the defaults. */
  finish?: [Num, Num];
  params?: Json;
  mods?: [string, Json?][];
  children?: Json[];
  /** More fields of the node (a code node's source, an instance's component). */
  extra?: Json;
}

let serial = 0;
/** The next node made is `n<start + 1>`. */
export function resetSerial(start = 0): void { serial = start; }

export function n(kind: string, o: NodeOptions = {}): Json {
  return {
    id: `n${++serial}`, kind, name: o.name ?? kind,
    transform: { position: o.at ?? [0, 0, 0], rotation: o.rot ?? [0, 0, 0], scale: o.scale ?? 1 },
    material: { color: o.color ?? [1, 1, 1], ...(o.finish ? { roughness: o.finish[0], metalness: o.finish[1] } : {}) },
    params: o.params ?? {},
    modifiers: (o.mods ?? []).map(([kind, params]) => ({ kind, params: params ?? {} })),
    children: o.children ?? [],
    ...o.extra,
  };
}
