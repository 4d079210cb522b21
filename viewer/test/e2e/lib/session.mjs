// One `shlight view` server + one browser page on it, for a test file.
import { startView } from './server.mjs';
import { launch, openViewer } from './browser.mjs';
import { viewArgs, SIZE } from './scene.mjs';

export async function viewerSession(mesh, light, { size = SIZE, args = null } = {}) {
  const srv = await startView(args || viewArgs(mesh, light));
  let browser;
  try {
    browser = await launch();
    const v = await openViewer(browser, srv.url, { width: size, height: size });
    return {
      srv, browser, ...v,
      async close() { await browser.close().catch(() => {}); await srv.stop(); },
    };
  } catch (e) {
    await browser?.close().catch(() => {});
    await srv.stop();
    throw new Error(`${e.message}\n--- shlight view output ---\n${srv.output()}`);
  }
}
