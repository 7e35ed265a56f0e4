# Sourced by the benchmarks that run OpenFOAM as a peer. openfoam_env APP...: makes OpenFOAM's
# applications callable (on PATH already, as Debian installs them in /usr/bin, or through its
# bashrc, FOAM_BASHRC first); returns 1 with the first APP that is missing in openfoam_missing.
# Call it in the script's own shell (not in $(...)): the bashrc sets the environment.
openfoam_env() {
  local rc app apps=("$@")
  if ! command -v "${apps[0]}" > /dev/null; then
    for rc in "${FOAM_BASHRC:-}" /usr/share/openfoam/etc/bashrc /usr/lib/openfoam/openfoam*/etc/bashrc /opt/openfoam*/etc/bashrc; do
      [[ -n $rc && -f $rc ]] || continue
      set +eu
      set -- # the bashrc reads its arguments as settings: give it none
      # shellcheck disable=SC1090
      source "$rc" > /dev/null 2>&1
      set -eu
      break
    done
  fi
  # Debian's packaged applications find their etc/ files (controlDict, cellModels) through WM_PROJECT_DIR
  if [ -z "${WM_PROJECT_DIR:-}" ] && [ -f /usr/share/openfoam/etc/controlDict ]; then
    export WM_PROJECT_DIR=/usr/share/openfoam
  fi
  for app in "${apps[@]}"; do
    command -v "$app" > /dev/null || { openfoam_missing=$app; return 1; }
  done
}
