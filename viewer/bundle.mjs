// Bundles the page's script (src/main.js and what it imports: three.js, its loaders, uPlot, the
// CSS as text) into one minified file with esbuild's API. Usage: node bundle.mjs OUT.js
import { buildSync } from 'esbuild';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
buildSync({
  entryPoints: [join(here, 'src/main.js')],
  outfile: process.argv[2],
  bundle: true,
  minify: true,
  format: 'iife',
  charset: 'ascii',
  loader: { '.css': 'text' },
  logLevel: 'warning',
});
