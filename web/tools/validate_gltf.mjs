// Validates glTF files with the Khronos glTF-Validator (npm gltf-validator, pinned in ../package.json).
// Usage: node validate_gltf.mjs FILE.glb|FILE.gltf ...  Prints one JSON object per file (errors,
// warnings, infos, hints, and the messages of errors and warnings); exit 1 if any file has an error
// or a warning.
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

let bad = false;
for (const file of process.argv.slice(2)) {
  const dir = path.dirname(file);
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    // .gltf files reference their .bin by a relative URI
    externalResourceFunction: (uri) => Promise.resolve(new Uint8Array(fs.readFileSync(path.join(dir, decodeURIComponent(uri))))),
  });
  const { numErrors, numWarnings, numInfos, numHints } = report.issues;
  const messages = report.issues.messages.filter((m) => m.severity <= 1)
    .map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`);
  console.log(JSON.stringify({ file, errors: numErrors, warnings: numWarnings, infos: numInfos, hints: numHints, messages }));
  if (numErrors > 0 || numWarnings > 0) bad = true;
}
process.exit(bad ? 1 : 0);
