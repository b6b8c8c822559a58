/**
 * Issue 28: the scene format's version, the migrations, the package's semver and the
 * changelog agree (README, "Versions and what is stable").
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { MIGRATIONS, SCENE_VERSION } from '../src/core/index.ts';

const root = new URL('../', import.meta.url);
const read = (path: string) => readFileSync(new URL(path, root), 'utf8');
const pkg = JSON.parse(read('package.json')) as { version: string };
const changelog = read('CHANGELOG.md');
const schema = JSON.parse(read('schema/scene.schema.json'));

describe('versions', () => {
  it('the package has a semver version', () => {
    expect(pkg.version).toMatch(/^\d+\.\d+\.\d+(-[0-9A-Za-z.-]+)?$/);
  });

  it('the migrations lead, one version at a time, from 1 to the format version', () => {
    let version = 1;
    for (const m of MIGRATIONS) {
      expect(m.from).toBe(version);
      expect(m.to).toBe(version + 1);
      version = m.to;
    }
    expect(version).toBe(SCENE_VERSION);
  });

  it('the published schema is of the format version', () => {
    expect(schema.properties.version.const).toBe(SCENE_VERSION);
    expect(schema.title).toContain(`version ${SCENE_VERSION}`);
  });

  it("the changelog has the package's version and says which format it writes", () => {
    const heading = `## [${pkg.version}]`;
    expect(changelog).toContain(heading);
    const section = changelog.slice(changelog.indexOf(heading)).split(/\n## /)[0];
    expect(section).toMatch(new RegExp(`writes version \\*\\*${SCENE_VERSION}\\*\\*`));
    expect(section).toMatch(
      new RegExp(`reads versions 1 and ${SCENE_VERSION}|reads versions 1 to ${SCENE_VERSION}`),
    );
  });
});
