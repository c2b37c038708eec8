# Writes the page's service worker with this build's hash (web/sw.js's @PHONGLAB_BUILD_HASH@):
# a hash of every file it caches, so that a new build is a new worker with a new cache.
# cmake -DSOURCE=web/sw.js -DOUT_DIR=build/web -DFILES=index.html,lab.js,... -P this
string(REPLACE "," ";" files "${FILES}")
set(all "")
foreach(f ${files})
  file(SHA256 ${OUT_DIR}/${f} h)
  string(APPEND all "${f}:${h};")
endforeach()
string(SHA256 hash "${all}")
string(SUBSTRING "${hash}" 0 16 PHONGLAB_BUILD_HASH)
configure_file(${SOURCE} ${OUT_DIR}/sw.js @ONLY)
