#include "recur/base/error.h"

namespace recur {

int exit_code(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Usage:
    case ErrorKind::Input:
      return 2;
    case ErrorKind::Unsupported:
      return 3;
    case ErrorKind::Limit:
      return 4;
    case ErrorKind::Internal:
      return 70;
  }
  return 70;
}

}  // namespace recur
