/**
 * The `instance` node kind: one use of a component, with values for its
 * parameters (scene/components/components.ts). Its parameters are the component's, so
 * the op declares none; its field is the component's, moved by its
 * transform, tinted by its colour and changed by its modifiers.
 */
import type { InstanceOp } from './types.ts';

export const instance: InstanceOp = {
  kind: 'instance',
  category: 'instance',
  label: 'Instance',
  description: 'One use of a component: the component\'s shape with its own values for the component\'s parameters. Edit the component and every instance follows.',
  signature: { children: 'none', output: 'component' },
  params: [],
  exactness: 'exact',
  exactnessNote: 'as exact as the component it stands for',
  citation: 'Isoform components (docs/parameters.md)',
};
