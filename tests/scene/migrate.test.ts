import { describe, expect, it } from 'vitest';
import { migrate, type MigrationSteps } from '../../src/scene/file/migrate.ts';
import { defaultSceneJson, validateDocument } from '../../src/scene/index.ts';

describe('migrate', () => {
  // The chain is tested with a made-up history of three versions; the real table has one step.
  const history: MigrationSteps = {
    1: (d) => ({ ...d, renamed: d.old, old: undefined, log: [...(d.log as string[] ?? []), '1->2'] }),
    2: (d) => ({ ...d, log: [...(d.log as string[]), '2->3'] }),
  };

  it('runs every step from the file version up, in order, and stamps each new version', () => {
    expect(migrate({ version: 1, old: 7 }, 1, history)).toEqual({ version: 3, renamed: 7, old: undefined, log: ['1->2', '2->3'] });
    expect(migrate({ version: 2, log: [] }, 2, history)).toEqual({ version: 3, log: ['2->3'] });
  });

  it('leaves a current-version document alone', () => {
    const doc = { version: 3, x: 1 };
    expect(migrate(doc, 3, history)).toBe(doc);
  });

  it('brings versions 1 to 9 to 10 (2 added the optional hidden flag, 3 optional render settings, 4 finishes, environments and a hit threshold in pixels, 5 limits on names and numbers, 6 parameters, components and code nodes, 7 imported meshes, 8 lattices, 9 text, 10 lists of points), and the loader refuses versions it does not know', () => {
    expect(migrate({ version: 1, root: { id: 'n1' } }, 1)).toEqual({ version: 10, root: { id: 'n1' } });
    for (const old of [1, 2, 3, 4, 5, 6, 7, 8, 9]) {
      const r = validateDocument({ ...defaultSceneJson, version: old, render: { maxSteps: 100 }, camera: { position: [1, 2, 3], target: [0, 0, 0], fov: 40 } });
      expect(r.ok && r.doc.version).toBe(10);
      expect(r.ok && r.notices).toEqual([]);
      expect(r.ok && r.doc.render).toMatchObject({ maxSteps: 100, shadows: true, ambientOcclusion: true, exposure: 1 });
      expect(r.ok && r.doc.camera.projection).toBe('perspective');
    }
    // Version 3's threshold was a fraction of the distance: 0.0005 is about a third of a pixel of a 45 degree view 600 pixels high.
    const v3 = validateDocument({ ...defaultSceneJson, version: 3, render: { hitEpsilon: 0.0005 } });
    expect(v3.ok && v3.doc.render.hitEpsilon).toBeCloseTo(0.362, 3);
    expect(v3.ok && v3.doc.render.environment).toBe('sky');
    const tiny = validateDocument({ ...defaultSceneJson, version: 3, render: { hitEpsilon: 1e-7 } });
    expect(tiny.ok && tiny.doc.render.hitEpsilon).toBe(0.01);
    for (const [version, message] of [[11, /version 11, made by a newer Isoform; this one reads versions up to 10/], [0, /positive integer, got 0/], [1.5, /positive integer/]] as const) {
      const r = validateDocument({ ...defaultSceneJson, version });
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.errors).toEqual([{ path: 'version', message: expect.stringMatching(message) }]);
    }
  });

  it('brings a version-7 gyroid to the lattice parameters: period to cell, half the wall to the whole, in an expression too (2 × (0.02 + 0.01)), in components too', () => {
    const gyroid = (params: Record<string, unknown>) => ({
      id: 'g', kind: 'gyroid', name: 'G', transform: { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 },
      material: { color: [1, 1, 1] }, params, modifiers: [], children: [],
    });
    const r = validateDocument({
      ...defaultSceneJson, version: 7,
      parameters: { wall: { value: 0.02 } },
      root: { ...defaultSceneJson.root, children: [gyroid({ period: 0.5, thickness: 0.03 })] },
      components: [{ id: 'c', name: 'C', parameters: { wall: { value: 0.02 } }, root: { ...gyroid({ period: 2, thickness: { expr: 'wall + 0.01' } }), id: 'g2' } }],
    });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.doc.root.children[0]!.params).toEqual({ cell: 0.5, thickness: 0.06, variant: 'sheet' });
    expect(r.doc.components![0]!.root.params).toMatchObject({ cell: 2, thickness: 0.06 });
    expect(r.notices).toEqual(['2 gyroids were brought to the lattice parameters (cell, and the whole wall\'s thickness)']);
  });
});
