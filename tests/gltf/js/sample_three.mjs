// node sample_three.mjs FILE.gltf|FILE.glb FRAMES FRAME_TIME OUT.bin: three.js as a glTF client.
// GLTFLoader parses the file, an AnimationMixer plays its first animation once (held at its last
// key after the end) and is set to the time of every frame f = 0 .. FRAMES-1 (f * FRAME_TIME
// seconds). OUT.bin receives, per frame and per glTF node (in the file's node order), the node's
// world position: FRAMES x nodes x 3 little-endian float64.
import { readFileSync, writeFileSync } from 'node:fs';
import { AnimationMixer, LoopOnce, Vector3 } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

// three's FileLoader (which reads a .gltf's embedded data: URI through fetch) reports progress with
// the browser's ProgressEvent, which node lacks: a stand-in with the fields it sets.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) {
    super(type);
    Object.assign(this, init);
  }
};

const [file, framesText, frameTimeText, out] = process.argv.slice(2);
if (!out) {
  console.error('usage: node sample_three.mjs FILE FRAMES FRAME_TIME OUT.bin');
  process.exit(2);
}
const frames = Number(framesText);
const frameTime = Number(frameTimeText);
const bytes = readFileSync(file);
const gltf = await new GLTFLoader().parseAsync(
  bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '');

// The scene's object of every glTF node, by the loader's own record of which node made it.
const nodeCount = gltf.parser.json.nodes.length;
const objects = new Array(nodeCount);
gltf.scene.traverse((object) => {
  const association = gltf.parser.associations.get(object);
  if (association && association.nodes !== undefined) objects[association.nodes] = object;
});
const missing = objects.findIndex((o) => o === undefined);
if (missing >= 0 || objects.length !== nodeCount) {
  console.error(`${file}: node ${missing} is not in the loaded scene`);
  process.exit(1);
}

const mixer = new AnimationMixer(gltf.scene);
if (gltf.animations.length > 0) {
  const action = mixer.clipAction(gltf.animations[0]);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
}
const positions = new Float64Array(frames * nodeCount * 3);
const world = new Vector3();
for (let f = 0; f < frames; ++f) {
  mixer.setTime(f * frameTime);
  gltf.scene.updateMatrixWorld(true);
  for (let n = 0; n < nodeCount; ++n) {
    objects[n].getWorldPosition(world);
    positions.set([world.x, world.y, world.z], (f * nodeCount + n) * 3);
  }
}
writeFileSync(out, Buffer.from(positions.buffer));
console.log(`${file}: ${frames} frames of ${nodeCount} nodes sampled by three.js`);
