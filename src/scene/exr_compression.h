// ExrCompression: how a shot's frames are compressed in their EXR files, a typed value from the
// shot file (or --compression) to the writer. io/exr_writer names each one and writes it.
#pragma once

namespace kao {

enum class ExrCompression { None, Rle, Zips, Zip, Piz, Pxr24, B44, B44a, Dwaa, Dwab };

}  // namespace kao
