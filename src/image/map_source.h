// A lighting map's source as a scene names it (builtin:NAME or an image file) and the mip chain
// it gives, made or read once and shared by both renderers, so that GL and the CPU reference
// sample the same texels.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "image/texture_sampler.h"

namespace phonglab {

// What a map's text may be, for messages and --help: "none, builtin:crate, ... or a PNG or
// JPEG file".
std::string mapSourceAccepted();
// Whether `text` can name a map: a built-in's name after "builtin:", or any other text that is
// not empty (a file's path, read when drawn). "none" is not a source (it means no map).
bool isMapSource(std::string_view text);

// The mip chain of `source`: a built-in made, a map the page has given (registerMap), or a
// file read (image/texture_file: InputFileError naming it). Each is kept after its first use, a
// file's with its version (size, inode, times), so that a frame of the lab does not read it
// again but an edited file is read anew. A file read once that cannot be read now (mid-save,
// moved away, broken) gives its last good read, and mapReadProblem says why; that version is
// not tried again until the file changes. Chains nobody holds are dropped past keepMapBytes.
std::shared_ptr<const MipChain> loadMap(const std::string& source);

// Why `source`'s file, once read, cannot be read now ("PATH: reason"), so that loadMap gives its
// last good read; empty when its last read was good or it was never read.
std::string mapReadProblem(const std::string& source);

// How many bytes of chains that nobody else holds are kept, at most; gives the last figure.
std::size_t keepMapBytes(std::size_t bytes);

// A map given as an image rather than a file (the page decodes the user's file itself): later
// loads of `name` get it.
void registerMap(const std::string& name, Image image);

}  // namespace phonglab
