// The Khronos glTF validator (web/node_modules/gltf-validator) on one file. Prints its summary as
// one line of JSON: {"numErrors", "numWarnings", "numInfos", "numHints", "messages": [...]}, the
// messages being "SEVERITY CODE pointer: text". Exit 1 when there are errors, 2 on failing to run.
// Usage: node tests/io/validate_gltf.mjs FILE.glb
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const require = createRequire(new URL('../../web/package.json', import.meta.url));
const file = process.argv[2];
if (!file) {
  console.error('usage: node validate_gltf.mjs FILE');
  process.exit(2);
}
try {
  const validator = require('gltf-validator');
  const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), { maxIssues: 100 });
  const severity = ['ERROR', 'WARNING', 'INFO', 'HINT'];
  const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
  console.log(JSON.stringify({
    numErrors, numWarnings, numInfos, numHints,
    messages: messages.map((m) => `${severity[m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`),
  }));
  process.exit(numErrors > 0 ? 1 : 0);
} catch (e) {
  console.error(`validate_gltf: ${e}`);
  process.exit(2);
}
