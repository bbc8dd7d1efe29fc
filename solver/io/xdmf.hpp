#pragma once
// XDMF sidecars (XDMF 2, www.xdmf.org) so that ParaView and VisIt open adlayer's HDF5 output
// as a time series with its fields: fd.h5 -> fd.xmf, grid.h5 -> grid.xmf, sph.h5 -> sph.xmf,
// next to the HDF5 file (which they reference by its name, so the pair moves together).
//
//   Domain / Grid (Collection, Temporal) / one Grid per output time with <Time Value="t~"/>:
//     profiles:  a Uniform 3DRectMesh of 1 x 1 x N nodes, x = z_tilde (VXVYVZ), every dataset
//                of the time group of length N a node Attribute;
//     particles: a Spatial collection of two Uniform Polyvertex grids (neutrals, ions), points
//                (z_tilde, 0, 0), every dataset of the species a node Attribute.
// Built from the HDF5 file as written (solver/io/hdf5_file.hpp), so it lists what is there.
#include <string>

namespace adl::io {

// "DIR/fd.h5" -> "DIR/fd.xmf".
std::string xdmf_path_for(const std::string& h5_path);
// Reads the HDF5 file (/profiles or /particles time groups) and writes its XDMF sidecar
// atomically; returns the sidecar's path. Throws std::runtime_error naming the file.
std::string write_xdmf_sidecar(const std::string& h5_path);

}  // namespace adl::io
