// SPDX-License-Identifier: MIT
#include "runtime/component.h"

namespace fdisim::runtime {

Component::Component(ComponentDecl declaration) : declaration_(std::move(declaration)) {
  check_declaration(declaration_);
}

}  // namespace fdisim::runtime
