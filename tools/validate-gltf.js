// tools/validate-gltf.js FILE.glb [--report R.json]: the Khronos glTF-Validator (npm package
// gltf-validator, installed by tools/setup under build/node) on one file. Prints the counts and
// each error on stdout; exit code 0 with no errors, 1 with some, 2 if the file cannot be read.
'use strict';
const fs = require('fs');
const path = require('path');
// tools/setup's copy, else one Node can find by itself.
const validator = (() => {
  try {
    return require(path.join(__dirname, '..', 'build', 'node', 'node_modules', 'gltf-validator'));
  } catch (e) {
    return require('gltf-validator');
  }
})();

const args = process.argv.slice(2);
const file = args[0];
const reportIndex = args.indexOf('--report');
if (!file) {
  console.error('usage: validate-gltf.js FILE.glb [--report R.json]');
  process.exit(2);
}
let bytes;
try {
  bytes = new Uint8Array(fs.readFileSync(file));
} catch (e) {
  console.error(`validate-gltf: ${file}: ${e.message}`);
  process.exit(2);
}
validator
  .validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  })
  .then((report) => {
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
    for (const m of i.messages) if (m.severity === 0) console.log(`  error ${m.code} at ${m.pointer || '-'}: ${m.message}`);
    for (const m of i.messages) if (m.severity === 1) console.log(`  warning ${m.code} at ${m.pointer || '-'}: ${m.message}`);
    if (reportIndex >= 0) fs.writeFileSync(args[reportIndex + 1], JSON.stringify(report, null, 1));
    process.exit(i.numErrors === 0 ? 0 : 1);
  })
  .catch((e) => {
    console.error(`validate-gltf: ${file}: ${e}`);
    process.exit(2);
  });
