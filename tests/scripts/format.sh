#!/usr/bin/env bash
# Layout test (ctest: script.format): every tracked C++ file follows the repository's
# .clang-format (etc/checkFormat lists those that do not and the command that fixes them).
set -euo pipefail
: "${PFEM_SOURCE_DIR:?set by ctest}"
exec "$PFEM_SOURCE_DIR/etc/checkFormat"
