// A real drop onto the page: a DataTransfer made in the page from the file's bytes, dispatched as
// dragenter → dragover → drop on the drop target (default: the canvas; the events bubble).
import fs from 'node:fs';
import path from 'node:path';

export async function dropFile(page, bytesOrFile, name, target = 'canvas') {
  const bytes = typeof bytesOrFile === 'string' ? fs.readFileSync(bytesOrFile) : bytesOrFile;
  const fileName = name || path.basename(bytesOrFile);
  const dt = await page.evaluateHandle(([b64, n]) => {
    const bin = atob(b64), u8 = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) u8[i] = bin.charCodeAt(i);
    const d = new DataTransfer();
    d.items.add(new File([u8], n, { type: 'application/octet-stream' }));
    return d;
  }, [Buffer.from(bytes).toString('base64'), fileName]);
  for (const type of ['dragenter', 'dragover', 'drop']) await page.dispatchEvent(target, type, { dataTransfer: dt });
  await dt.dispose();
}
