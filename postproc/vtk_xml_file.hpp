#pragma once
// Internal to postproc/ (includes VTK): write a VTK XML dataset atomically, binary and
// zlib-compressed, through the writer type W (vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter).
#include <vtkNew.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace pkm::postproc {

template <class Writer, class Data>
void write_vtk_xml_atomically(const std::string& path, Data* data) {
  const std::filesystem::path target(path);
  if (target.has_parent_path()) core::create_folders(target.parent_path().string());
  const std::string tmp = core::temporary_path_for(path);
  vtkNew<Writer> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1)
    throw core::Error(core::ErrorKind::io, "cannot write " + path + ": VTK could not write " + tmp);
  core::commit_temporary(tmp, path);
}

}  // namespace pkm::postproc
