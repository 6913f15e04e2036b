// A plain Node process that runs Dawn (the `webgpu` package) for the tests.
// Dawn aborts inside Vitest's workers, and a Dawn process left idle between
// calls or given several modules in a row crashes, so each call gets a fresh
// process (one request per call in practice): JSON requests,
// one per line, in a file; responses, one per line, in another; then it exits.
import { appendFileSync, readFileSync } from 'node:fs';
import { create, globals } from 'webgpu';

Object.assign(globalThis, globals);
process.env.VK_ICD_FILENAMES ??= '/usr/lib/chromium/vk_swiftshader_icd.json';

const devices = new Map();
async function getDevice(kind) {
  if (!devices.has(kind)) {
    devices.set(kind, (async () => {
      const adapter = await create(kind === 'null' ? ['backend=null'] : []).requestAdapter();
      if (!adapter) throw new Error(`no WebGPU adapter for ${kind === 'null' ? 'validation' : 'compute'}`);
      return adapter.requestDevice();
    })());
  }
  return devices.get(kind);
}

let serial = 0;
const keep = []; // Dawn objects must outlive this short process; never let V8 collect them
async function messages(device, code) {
  // Dawn caches modules by source; compiling a source again after its first
  // module was collected aborts the process, so every request is made unique.
  serial += 1;
  const module = device.createShaderModule({ code: `${code}\n// request ${serial}\n` });
  keep.push(module);
  const info = await module.getCompilationInfo();
  return info.messages.map((m) => ({ type: m.type, line: m.lineNum, column: m.linePos, message: m.message }));
}

async function compute({ code, buffers, dispatch, resultBinding, resultBytes }) {
  const d = await getDevice('compute');
  const errors = (await messages(d, code)).filter((m) => m.type === 'error');
  if (errors.length > 0) throw new Error(`WGSL errors: ${errors.map((m) => `${m.line}:${m.column} ${m.message}`).join('; ')}`);
  const pipeline = d.createComputePipeline({ layout: 'auto', compute: { module: d.createShaderModule({ code: `${code}\n// request ${serial}\n` }), entryPoint: 'main' } });
  const entries = buffers.map(({ binding, data }) => {
    const f = new Float32Array(data);
    const buffer = d.createBuffer({ size: Math.max(16, f.byteLength), usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    d.queue.writeBuffer(buffer, 0, f);
    return { binding, resource: { buffer } };
  });
  const results = d.createBuffer({ size: resultBytes, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
  const readback = d.createBuffer({ size: resultBytes, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
  entries.push({ binding: resultBinding, resource: { buffer: results } });
  const bindGroup = d.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries });
  const enc = d.createCommandEncoder();
  const pass = enc.beginComputePass();
  pass.setPipeline(pipeline);
  pass.setBindGroup(0, bindGroup);
  pass.dispatchWorkgroups(dispatch);
  pass.end();
  enc.copyBufferToBuffer(results, 0, readback, 0, resultBytes);
  d.queue.submit([enc.finish()]);
  await readback.mapAsync(GPUMapMode.READ);
  const out = Array.from(new Float32Array(readback.getMappedRange().slice(0)));
  readback.unmap();
  return out;
}

// Requests come in a file (argv[2]) and answers go to one (argv[3]): Dawn aborts
// when the process's standard streams are pipes.
const input = readFileSync(process.argv[2], 'utf8');
(async () => {
  for (const line of input.split('\n')) {
    if (line.trim() === '') continue;
    const req = JSON.parse(line);
    try {
      const result = req.op === 'validate' ? await messages(await getDevice('null'), req.code) : await compute(req);
      appendFileSync(process.argv[3], `${JSON.stringify({ id: req.id, result })}\n`);
    } catch (e) {
      appendFileSync(process.argv[3], `${JSON.stringify({ id: req.id, error: String(e?.message ?? e) })}\n`);
    }
  }
  // Dawn's teardown at exit can abort; once the answers are out there is nothing left to tear down.
  process.kill(process.pid, 'SIGKILL');
})();
