// `cargo xtask build`'s last step: a gzip (level 9) and a brotli (quality 11) copy beside each
// file named on the command line, `<file>.gz` and `<file>.br`, for servers that send a file's
// precompressed copy when the browser accepts its encoding (xtask/src/server.rs, and
// docs/build.md for other hosts). Node's zlib has both codecs, so nothing is installed.
//
//   node xtask/precompress.mjs FILE...
//
// Prints one line per file: its size raw, gzipped and in brotli.

import { readFileSync, writeFileSync } from 'node:fs';
import { brotliCompressSync, constants, gzipSync } from 'node:zlib';

for (const file of process.argv.slice(2)) {
  const raw = readFileSync(file);
  const gz = gzipSync(raw, { level: 9 });
  const br = brotliCompressSync(raw, {
    params: {
      [constants.BROTLI_PARAM_QUALITY]: constants.BROTLI_MAX_QUALITY,
      [constants.BROTLI_PARAM_SIZE_HINT]: raw.length,
      [constants.BROTLI_PARAM_LGWIN]: constants.BROTLI_MAX_WINDOW_BITS,
    },
  });
  writeFileSync(`${file}.gz`, gz);
  writeFileSync(`${file}.br`, br);
  console.log(`${file}\t${raw.length}\t${gz.length}\t${br.length}`);
}
