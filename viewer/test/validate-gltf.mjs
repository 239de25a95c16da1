// Validates glTF / GLB files with the Khronos glTF-Validator (the reference implementation of
// the glTF 2.0 specification): what cager writes must load in any conforming viewer.
//
// Usage: node test/validate-gltf.mjs FILE.glb [FILE.glb ...]
// Prints one JSON line per file ({file, errors, warnings, infos, messages}); exits 1 if any file
// has an error, 2 if the validator cannot run.
import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';
import validator from 'gltf-validator';

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node test/validate-gltf.mjs FILE.glb [FILE.glb ...]');
  process.exit(2);
}
let failed = false;
for (const file of files) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, { uri: basename(file), maxIssues: 50 });
  const issues = report.issues;
  const line = {
    file,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    messages: issues.messages.map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`),
  };
  console.log(JSON.stringify(line));
  failed ||= issues.numErrors > 0;
}
process.exit(failed ? 1 : 0);
