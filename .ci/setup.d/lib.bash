# Sourced by every .ci/setup.d/*.sh (this file is not one of them: .ci/setup runs *.sh only).
#
# A setup script declares what its part of the build needs, then calls `setup_main "$@"`:
#   need_apt PACKAGE COMMAND WHY     a Debian package; COMMAND must then be on PATH ("-": none,
#                                    dpkg's record alone says whether it is installed)
#   need_user NAME CHECK INSTALL WHY [COMMAND]
#                                    a piece a user installs without root (rustup, cargo):
#                                    CHECK is a shell command that succeeds when it is there,
#                                    INSTALL the command that installs it, COMMAND one it puts
#                                    on PATH (for the stamp of .ci/setup)
#   need_cmd COMMAND HOWTO WHY       a command no script installs (cargo, rustup): HOWTO is the
#                                    shell command that installs it
#   need_manual NAME CHECK HOWTO WHY something no script installs, found by the shell command
#                                    CHECK (run only once every need_cmd command is there)
#   show_version COMMAND...          printed after an install, to show what is there
#   before_apt() { ...; }            (optional) run before apt-get, with the sudo prefix as arguments
#
# `script.sh --missing` installs nothing; it prints what is missing, one line each:
#   KIND<TAB>NAME<TAB>HOW<TAB>WHY     KIND apt (HOW: the package), user (HOW: the command) or manual
# `script.sh --commands` prints the commands it probes (for .ci/setup's stamp), one a line.
# `script.sh` installs what is missing: apt-get as root, or through `sudo -n` (a sudo that
# asks no password), then the user-level pieces as the calling user. Idempotent.

_apt_pkgs=() _apt_cmds=() _apt_why=()
_user_names=() _user_checks=() _user_installs=() _user_why=() _user_cmds=()
_cmd_names=() _cmd_howto=() _cmd_why=()
_manual_names=() _manual_checks=() _manual_howto=() _manual_why=()
_versions=()

need_apt() { _apt_pkgs+=("$1"); _apt_cmds+=("$2"); _apt_why+=("$3"); }
need_user() {
  _user_names+=("$1"); _user_checks+=("$2"); _user_installs+=("$3"); _user_why+=("$4")
  [ -z "${5:-}" ] || _user_cmds+=("$5")
}
need_cmd() { _cmd_names+=("$1"); _cmd_howto+=("$2"); _cmd_why+=("$3"); }
need_manual() { _manual_names+=("$1"); _manual_checks+=("$2"); _manual_howto+=("$3"); _manual_why+=("$4"); }
show_version() { _versions+=("$*"); }

# The apt packages that are missing, one a line: not installed according to dpkg (on Debian),
# or their command is not on PATH.
_missing_apt() {
  local i installed=""
  [ "${#_apt_pkgs[@]}" -gt 0 ] || return 0
  if command -v dpkg-query >/dev/null 2>&1; then
    installed="$(dpkg-query -W -f='${Package} ${Status}\n' "${_apt_pkgs[@]}" 2>/dev/null | awk '$NF == "installed" { print $1 }')"
  fi
  for i in "${!_apt_pkgs[@]}"; do
    local pkg="${_apt_pkgs[$i]}" cmd="${_apt_cmds[$i]}"
    if [ "$cmd" != "-" ] && ! command -v "$cmd" >/dev/null 2>&1; then
      echo "$i"
    elif command -v dpkg-query >/dev/null 2>&1 && ! grep -qx "$pkg" <<<"$installed"; then
      echo "$i"
    fi
  done
}

_cmds_ok() {
  local c
  for c in "${_cmd_names[@]}"; do command -v "$c" >/dev/null 2>&1 || return 1; done
}

_missing_manual() {
  local i
  _cmds_ok || return 0
  for i in "${!_manual_names[@]}"; do
    bash -c "${_manual_checks[$i]}" >/dev/null 2>&1 || echo "$i"
  done
}

_missing_user() {
  local i
  _cmds_ok || return 0  # without cargo and rustup the checks cannot run; need_cmd reports them
  for i in "${!_user_names[@]}"; do
    bash -c "${_user_checks[$i]}" >/dev/null 2>&1 || echo "$i"
  done
}

_report() {
  local i
  for i in "${!_cmd_names[@]}"; do
    command -v "${_cmd_names[$i]}" >/dev/null 2>&1 || printf 'manual\t%s\t%s\t%s\n' "${_cmd_names[$i]}" "${_cmd_howto[$i]}" "${_cmd_why[$i]}"
  done
  for i in $(_missing_manual); do
    printf 'manual\t%s\t%s\t%s\n' "${_manual_names[$i]}" "${_manual_howto[$i]}" "${_manual_why[$i]}"
  done
  for i in $(_missing_apt); do
    printf 'apt\t%s\t%s\t%s\n' "${_apt_pkgs[$i]}" "${_apt_pkgs[$i]}" "${_apt_why[$i]}"
  done
  for i in $(_missing_user); do
    printf 'user\t%s\t%s\t%s\n' "${_user_names[$i]}" "${_user_installs[$i]}" "${_user_why[$i]}"
  done
}

_install() {
  local i missing=() sudo=()
  for i in "${!_cmd_names[@]}"; do
    if ! command -v "${_cmd_names[$i]}" >/dev/null 2>&1; then
      echo "$0: ${_cmd_names[$i]} is missing (${_cmd_why[$i]}); install it with: ${_cmd_howto[$i]}" >&2
      return 1
    fi
  done
  for i in $(_missing_manual); do
    echo "$0: ${_manual_names[$i]} is missing (${_manual_why[$i]}); install it with: ${_manual_howto[$i]}" >&2
    return 1
  done
  for i in $(_missing_apt); do missing+=("${_apt_pkgs[$i]}"); done
  if [ "${#missing[@]}" -gt 0 ]; then
    if [ "$(id -u)" -ne 0 ]; then
      sudo=(sudo -n)
    fi
    if declare -F before_apt >/dev/null; then
      before_apt "${sudo[@]}"
    fi
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
  fi
  for i in $(_missing_user); do
    echo "$0: ${_user_installs[$i]}"
    bash -c "${_user_installs[$i]}"
  done
  for i in "${!_versions[@]}"; do
    bash -c "${_versions[$i]}" 2>&1 | head -n 1
  done
}

setup_main() {
  case "${1:-}" in
    --missing) _report ;;
    --commands)
      local c
      for c in "${_apt_cmds[@]}" "${_cmd_names[@]}" "${_user_cmds[@]}"; do [ "$c" = "-" ] || echo "$c"; done
      ;;
    "") _install ;;
    *) echo "usage: $0 [--missing|--commands]" >&2; return 2 ;;
  esac
}
