// node validate.mjs FILE.gltf|FILE.glb: the Khronos glTF validator's report on one file. Prints
// every error and warning and the counts; exits 0 only with no error and no warning (infos and
// hints are printed as counts).
import { readFileSync } from 'node:fs';
import { validateBytes } from 'gltf-validator';

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate.mjs FILE.gltf|FILE.glb');
  process.exit(2);
}
const report = await validateBytes(new Uint8Array(readFileSync(file)), {
  uri: file,
  maxIssues: 0,  // all of them
  // The export is one self-contained file: an external resource is a finding, not a read.
  externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}`)),
});
const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
const severity = ['error', 'warning', 'info', 'hint'];
for (const m of messages)
  if (m.severity <= 1) console.log(`${severity[m.severity]} ${m.code} at ${m.pointer ?? m.offset ?? ''}: ${m.message}`);
console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos, ${numHints} hints ` +
            `(validator ${report.validatorVersion})`);
process.exit(numErrors === 0 && numWarnings === 0 ? 0 : 1);
