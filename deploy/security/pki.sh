# shellcheck shell=bash
# deploy/security/pki.sh: the public-key infrastructure of a secure FLAM run, with openssl
# (Debian package openssl). Sourced by deploy/flam; docs/security.md explains the layout.
#
# A run's security folder (mode 700):
#   identity_ca.pem  identity_ca.key        the identity CA: issues each process's certificate
#   permissions_ca.pem  permissions_ca.key  the permissions CA: signs governance and permissions
#   governance.xml  governance.p7s          the run's governance, unsigned and signed
#   <name>/cert.pem  <name>/key.pem  <name>/permissions.p7s   one per process (learner, reward-0,
#                                                             actor-3, monitor, ...)
# The CA keys never leave the host that made them; other hosts get the CA certificates, the
# governance and their own processes' folders (deploy/flam security --hosts FILE --host NAME).
#
# Functions take the folder first; FLAM_SECURITY_TOOL is the flam-security executable and
# PKI_DOC_FLAGS the flags it gets (--config, --run, --domain, --set ...), so the documents name the
# run's domain, partition and protection.

# pki_ca DIR NAME SUBJECT DAYS USAGE: a self-signed CA (EC P-256) DIR/NAME.pem + DIR/NAME.key
# with key usage USAGE (the permissions CA signs documents itself, so it needs digitalSignature:
# S/MIME verification refuses the signer otherwise).
pki_ca() {
  local dir=$1 name=$2 subject=$3 days=$4 usage=$5
  openssl req -x509 -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 \
    -days "$days" -subj "$subject" -keyout "$dir/$name.key" -out "$dir/$name.pem" \
    -addext "basicConstraints=critical,CA:TRUE,pathlen:0" \
    -addext "keyUsage=critical,$usage" 2>/dev/null ||
    { echo "pki: openssl could not make the CA $dir/$name.pem" >&2; return 1; }
  chmod 600 "$dir/$name.key"
}

# pki_sign DIR IN OUT: S/MIME signature of IN by the permissions CA (what both vendors verify).
pki_sign() {
  local dir=$1
  openssl smime -sign -text -in "$2" -out "$3" -signer "$dir/permissions_ca.pem" \
    -inkey "$dir/permissions_ca.key" 2>/dev/null ||
    { echo "pki: openssl could not sign $2" >&2; return 1; }
}

# pki_init DIR RUN DAYS: the run's two CAs and its signed governance, once; later calls keep them
# (a restarted process must still be trusted by the others).
pki_init() {
  local dir=$1 run=$2 days=$3
  command -v openssl >/dev/null || { echo "pki: openssl is missing (Debian package openssl)" >&2; return 1; }
  mkdir -p "$dir" && chmod 700 "$dir"
  if [[ ! -f $dir/identity_ca.pem ]]; then
    pki_ca "$dir" identity_ca "/CN=flam $run identity CA" "$days" keyCertSign,cRLSign || return 1
    pki_ca "$dir" permissions_ca "/CN=flam $run permissions CA" "$days" \
      digitalSignature,keyCertSign,cRLSign || return 1
  fi
  if [[ ! -f $dir/governance.p7s ]]; then
    "$FLAM_SECURITY_TOOL" governance "${PKI_DOC_FLAGS[@]}" >"$dir/governance.xml" || return 1
    pki_sign "$dir" "$dir/governance.xml" "$dir/governance.p7s" || return 1
  fi
}

# pki_issue DIR NAME ROLE VENDOR DAYS: the identity certificate (not a CA), key and signed
# permissions (ROLE's grants) of one process that runs DDS implementation VENDOR, in DIR/NAME/;
# kept if already there for the same vendor.
#
# Mixed-vendor runs: Fast DDS 2.9 opens every handshake with a DH+MODP-2048-256 key that
# Cyclone 0.10 cannot decode, so a Fast DDS participant must never be the one that opens. The
# participant with the smaller GUID opens, and both vendors derive the GUID's top bits from the
# SHA-256 of the certificate's subject; so Cyclone processes get a subject in the low half of the
# GUID space and Fast DDS processes one in the high half ("CN=NAME", or "CN=NAME.K" for the first
# K that lands there). docs/security.md §3.
pki_issue() {
  local dir=$1 name=$2 role=$3 vendor=$4 days=$5 out=$1/$2
  [[ -f $out/permissions.p7s && $(cat "$out/vendor" 2>/dev/null) == "$vendor" ]] && return 0
  [[ -f $dir/identity_ca.key ]] ||
    { echo "pki: $dir has no identity CA key: issue certificates on the host that made the run's CAs" >&2; return 1; }
  local want
  case "$vendor" in cyclone) want=low ;; fastdds) want=high ;; *) echo "pki: unknown vendor '$vendor'" >&2; return 1 ;; esac
  rm -rf "$out" && mkdir -p "$out" && chmod 700 "$out"
  local ext cn=$name k=0
  ext=$(mktemp)
  printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature\n' >"$ext"
  while :; do
    if ! openssl req -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -subj "/CN=$cn" \
           -keyout "$out/key.pem" -out "$out/cert.csr" 2>/dev/null ||
       ! openssl x509 -req -in "$out/cert.csr" -CA "$dir/identity_ca.pem" -CAkey "$dir/identity_ca.key" \
           -set_serial "0x$(openssl rand -hex 16)" -days "$days" -sha256 -extfile "$ext" \
           -out "$out/cert.pem" 2>/dev/null; then
      rm -f "$ext"
      echo "pki: openssl could not issue the certificate of $name" >&2
      return 1
    fi
    [[ $("$FLAM_SECURITY_TOOL" guid-half --certificate "$out/cert.pem") == "$want" ]] && break
    k=$((k + 1)); cn=$name.$k
    ((k < 64)) || { rm -f "$ext"; echo "pki: no subject for $name in the $want GUID half" >&2; return 1; }
  done
  rm -f "$ext" "$out/cert.csr"
  chmod 600 "$out/key.pem"
  "$FLAM_SECURITY_TOOL" permissions --certificate "$out/cert.pem" --role "$role" --days "$days" \
    "${PKI_DOC_FLAGS[@]}" >"$out/permissions.xml" || return 1
  pki_sign "$dir" "$out/permissions.xml" "$out/permissions.p7s" || return 1
  echo "$vendor" >"$out/vendor"
}

# pki_flags DIR NAME: the --set flags that give a process its files.
pki_flags() {
  local dir=$1 name=$2
  printf '%s\n' --set transport.security.enable=true \
    --set "transport.security.identity_ca=$dir/identity_ca.pem" \
    --set "transport.security.permissions_ca=$dir/permissions_ca.pem" \
    --set "transport.security.governance=$dir/governance.p7s" \
    --set "transport.security.certificate=$dir/$name/cert.pem" \
    --set "transport.security.private_key=$dir/$name/key.pem" \
    --set "transport.security.permissions=$dir/$name/permissions.p7s"
}
