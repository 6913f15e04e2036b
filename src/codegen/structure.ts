/**
 * The structure/values split. `structureKey(doc)` is the document's shape
 * (plan.ts): node kinds, structural parameters, modifier stacks, and which
 * signatures each combiner's children have, never how many share one, and no
 * runtime value. An edit that keeps the key is a values edit: the program on
 * screen draws the new document once its values are packed (`packValues`),
 * with no new shader. Adding, duplicating or deleting a child whose signature
 * its combiner already has keeps the key.
 */
import { shownScene, type SceneDocument } from '../scene/index.ts';
import { Shapes } from './plan.ts';

export function structureKey(doc: SceneDocument): string {
  // Hiding or showing a node changes the code; hidden nodes' own edits do not.
  return new Shapes(shownScene(doc)).shape();
}
