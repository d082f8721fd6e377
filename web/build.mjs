// Build the viewer into ../lscnn/service/static/ (the files the service serves at / and /static/).
//   npm ci && npm run build
import { copyFileSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as esbuild from 'esbuild';

const here = dirname(fileURLToPath(import.meta.url));
const out = join(here, '..', 'lscnn', 'service', 'static');
mkdirSync(out, { recursive: true });

const common = { bundle: true, minify: true, target: 'es2020', logLevel: 'info', legalComments: 'eof' };
await esbuild.build({
  ...common,
  entryPoints: [join(here, 'src', 'main.js')],
  format: 'iife',
  outfile: join(out, 'viewer.js'),
});
await esbuild.build({ ...common, entryPoints: [join(here, 'src', 'style.css')], outfile: join(out, 'viewer.css') });
copyFileSync(join(here, 'index.html'), join(out, 'index.html'));

const three = JSON.parse(readFileSync(join(here, 'node_modules', 'three', 'package.json'), 'utf8'));
const license = readFileSync(join(here, 'node_modules', 'three', 'LICENSE'), 'utf8');
writeFileSync(
  join(out, 'THIRD-PARTY-LICENSES.txt'),
  `viewer.js bundles three.js ${three.version} (https://threejs.org), under this licence:\n\n${license}`,
);
