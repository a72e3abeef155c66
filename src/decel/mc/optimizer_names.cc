// The optimiser's algorithm names (optimizer.h), apart from optimizer.cc: the deck layer reads
// them for every deck (the study section), and a program that runs no study (the static
// `decel`, CMakeLists.txt) then links without NLopt.
#include "decel/mc/optimizer.h"

namespace decel::mc {

const char* ToString(Algorithm a) {
  switch (a) {
    case Algorithm::kCobyla:
      return "cobyla";
    case Algorithm::kBobyqa:
      return "bobyqa";
    case Algorithm::kDirectL:
      return "direct_l";
    case Algorithm::kCrs2:
      return "crs2";
    case Algorithm::kIsres:
      return "isres";
  }
  return "cobyla";
}

bool IsGlobal(Algorithm a) {
  return a == Algorithm::kDirectL || a == Algorithm::kCrs2 || a == Algorithm::kIsres;
}

}  // namespace decel::mc
