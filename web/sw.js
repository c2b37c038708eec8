// phonglab's service worker: the page works offline once loaded, and starts from its own copies
// on the next visit. The cache is this build's (its name holds a hash of every file, stamped in
// by the build: cmake/StampServiceWorker.cmake), so its copies are served first without asking
// the network: a new build is a new sw.js, which the browser installs beside the old one, and
// the old build's cache is dropped when the new one takes over.
const CACHE = "phonglab-@PHONGLAB_BUILD_HASH@";
const FILES = ["./", "index.html", "lab.js", "lab.css", "phonglab.js", "phonglab.wasm"];

self.addEventListener("install", (event) => {
  // From the server, not the browser's HTTP cache, which may still hold the last build's.
  event.waitUntil(caches.open(CACHE)
    .then((c) => c.addAll(FILES.map((f) => new Request(f, { cache: "reload" }))))
    .then(() => self.skipWaiting()));
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    caches.keys()
      .then((names) => Promise.all(names.filter((n) => n !== CACHE).map((n) => caches.delete(n))))
      .then(() => self.clients.claim()));
});

self.addEventListener("fetch", (event) => {
  if (event.request.method !== "GET") return;
  // The build's own files from its cache (the page's query is its scene: the same file for
  // every query); anything else from the network, not kept.
  event.respondWith(
    caches.open(CACHE).then((c) => c.match(event.request, { ignoreSearch: true }))
      .then((kept) => kept || fetch(event.request)));
});
