// ASCII outputs through a temporary name (see io.hpp).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include "mcsph/io.hpp"

namespace mcsph {
PetscErrorCode AsciiOutputOpen(MPI_Comm comm, const char option[], const char spec[], const PetscReal *continue_below,
                               AsciiOutput *out)
{
  PetscMPIInt rank;
  std::string kept;
  PetscBool   header = PETSC_FALSE;

  PetscFunctionBeginUser;
  out->path.clear();
  if (!spec[0] || !strcmp(spec, "ascii") || !strcmp(spec, "stdout") || !strcmp(spec, "ascii:stdout")) {
    PetscCall(PetscViewerASCIIGetStdout(comm, &out->viewer));
    PetscCall(PetscObjectReference((PetscObject)out->viewer));
    PetscFunctionReturn(0);
  }
  PetscCheck(!strncmp(spec, "ascii:", 6) && spec[6], comm, PETSC_ERR_ARG_WRONG, "%s takes ascii[:FILE], got '%s'",
             option, spec);
  PetscCheck(!strchr(spec + 6, ':'), comm, PETSC_ERR_ARG_WRONG, "%s takes ascii[:FILE] (no viewer format), got '%s'",
             option, spec);
  out->path             = spec + 6;
  const std::string tmp = out->path + ".tmp";
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (continue_below && !rank) {
    std::ifstream in(tmp);
    if (!in.good()) in = std::ifstream(out->path);
    std::string line;
    while (in.good() && std::getline(in, line)) {
      if (line.empty()) continue;
      if (line[0] == '#') {
        kept += line + "\n";
        header = PETSC_TRUE;
        continue;
      }
      char        *end;
      const double k = strtod(line.c_str(), &end);
      if (end != line.c_str() && k < *continue_below) kept += line + "\n";
    }
  }
  PetscCallMPI(MPI_Bcast(&header, 1, MPIU_BOOL, 0, comm));
  if (header) out->need_header = PETSC_FALSE;
  // Opened now, so that a path that cannot be written fails before the run, not after it.
  PetscCall(PetscViewerASCIIOpen(comm, tmp.c_str(), &out->viewer));
  if (!kept.empty()) PetscCall(PetscViewerASCIIPrintf(out->viewer, "%s", kept.c_str()));
  PetscFunctionReturn(0);
}

PetscErrorCode AsciiOutputClose(MPI_Comm comm, AsciiOutput *out, PetscBool keep)
{
  PetscMPIInt rank;
  int         err = 0;

  PetscFunctionBeginUser;
  if (!out->viewer) PetscFunctionReturn(0);
  PetscCall(PetscViewerFlush(out->viewer));
  PetscCall(PetscViewerDestroy(&out->viewer));
  if (out->path.empty()) PetscFunctionReturn(0);
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const std::string tmp = out->path + ".tmp";
  if (!rank) {
    if (keep) err = rename(tmp.c_str(), out->path.c_str()) ? errno : 0;
    else remove(tmp.c_str());
  }
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, comm));
  PetscCheck(!err, comm, PETSC_ERR_FILE_WRITE, "Cannot rename %s to %s: %s", tmp.c_str(), out->path.c_str(),
             strerror(err));
  out->path.clear();
  PetscFunctionReturn(0);
}
} // namespace mcsph
