import { readFileSync } from 'node:fs';
import { deflateSync, strToU8 } from 'fflate';
import { describe, expect, it } from 'vitest';
import { createDefaultScene, MAX_LINK_CHARS, openShareFragment, shareFragment, validateDocument } from '../../src/scene/index.ts';
import { sceneOfSize } from '../helpers/scenes.ts';

describe('share links', () => {
  it('carry a document through the URL fragment unchanged', () => {
    const gallery = validateDocument(JSON.parse(readFileSync('public/examples/gallery.json', 'utf8')));
    if (!gallery.ok) throw new Error('bad gallery');
    for (const doc of [createDefaultScene(), gallery.doc]) {
      const link = shareFragment(doc);
      if (!link.ok) throw new Error(link.error);
      expect(link.fragment).toMatch(/^#scene=[A-Za-z0-9_-]+$/);
      const back = openShareFragment(link.fragment);
      expect(back.ok && back.doc).toEqual(doc);
    }
    // Deflate keeps a 54-shape scene well inside the limit.
    const g = shareFragment(gallery.doc);
    expect(g.ok && g.fragment.length).toBeLessThan(MAX_LINK_CHARS / 4);
  });

  it('refuse scenes too large for a link, and damaged or invalid links, saying why', () => {
    const big = shareFragment(sceneOfSize(3000));
    expect(big.ok).toBe(false);
    expect(!big.ok && big.error).toMatch(/too large for a link \([\d,]+ characters; links hold 32,000\): Save it as a file, or Embed it on a page, instead/);
    const good = shareFragment(createDefaultScene());
    if (!good.ok) throw new Error(good.error);
    const cut = openShareFragment(good.fragment.slice(0, good.fragment.length / 2));
    expect(!cut.ok && cut.error).toMatch(/damaged/);
    expect(openShareFragment('#other=1')).toEqual({ ok: false, error: 'This link holds no scene' });
    // A link made by hand (or by a newer Isoform) with a bad value names the path.
    const bad = JSON.parse(JSON.stringify(createDefaultScene()));
    bad.root.children[1].children[0].params.radius = -1;
    const bytes = deflateSync(strToU8(JSON.stringify(bad)));
    const fragment = `#scene=${Buffer.from(bytes).toString('base64url')}`;
    const r = openShareFragment(fragment);
    expect(!r.ok && r.error).toMatch(/not valid: root\.children\[1\]\.children\[0\]\.params\.radius: -1 is below the minimum 0/);
  });
});
