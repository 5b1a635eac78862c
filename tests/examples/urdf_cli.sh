#!/usr/bin/env bash
# urdf_info and urdf_tracking from the command line: urdf_info's M(q) and C(q, q̇)q̇ + G(q) for the
# paper's arm (eq. 67) and a cart-pole (a prismatic joint, on both engines) against closed forms
# computed here independently (awk), its listing of the 3-joint arm, a Drake-style file's warnings,
# a short tracking run's files and lines, and bad input (exit 2, one line naming the culprit,
# nothing written).
#   urdf_cli.sh URDF_INFO URDF_TRACKING MODELS_DIR
set -u
info=$1 tracking=$2 models=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# --- urdf_info against eq. 67 (m1 = 12.1, m2 = 3.59, L1 = 0.30, L2 = 0.41, g = 9.81) ----------
out=$("$info" "$models/scorbot_2link.urdf" --q 0.3,-1.2 --qdot 0.5,2) || fail "urdf_info exited $?"
printf '%s\n' "$out" | grep -q "1 shoulder continuous parent world child upper_arm axis (0, -1, 0)" || fail "joint 1 line: $out"
printf '%s\n' "$out" | grep -q "2 elbow continuous" || fail "joint 2 line"
printf '%s\n' "$out" | grep -q "upper_arm mass 12.1 kg" || fail "link mass line"
rows=$(printf '%s\n' "$out" | awk '/^M\(q\):/{m=1; next} /^C\(q, qdot\)/{m=0; b=1; next} /^G\(q\):/{b=0} m||b {print $1, $2}')
printf '%s\n' "$rows" | awk -v q1=0.3 -v q2=-1.2 -v d1=0.5 -v d2=2 '
  BEGIN { m1 = 12.1; m2 = 3.59; l1 = 0.30; l2 = 0.41; g = 9.81
          c2 = cos(q2); s2 = sin(q2); c1 = cos(q1); c12 = cos(q1 + q2)
          e[1] = (m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2 * m2 * l1 * l2 * c2; e[2] = m2 * l2 * l2 + m2 * l1 * l2 * c2
          e[3] = e[2]; e[4] = m2 * l2 * l2
          e[5] = -m2 * l1 * l2 * s2 * (d2 * d2 + 2 * d1 * d2) + (m1 + m2) * g * l1 * c1 + m2 * g * l2 * c12
          e[6] = m2 * l1 * l2 * s2 * d1 * d1 + m2 * g * l2 * c12 }
  { v[++k] = $1; v[++k] = $2 }
  END { if (k != 6) { print "expected 6 numbers, got " k; exit 1 }
        for (i = 1; i <= 6; ++i) { d = v[i] - e[i]; if (d < 0) d = -d
          if (d > 1e-12 * (1 + (e[i] < 0 ? -e[i] : e[i]))) { print "entry " i ": " v[i] " != " e[i]; exit 1 } } }' \
  || fail "urdf_info's M and bias differ from eq. 67"

# A cart (prismatic along x, mc = 1.5 kg) carrying a pole (point mass m = 0.4 kg at l = 0.6 m
# about -y): M = [[mc + m, -m l s], [-m l s, m l^2]], C q̇ + G = (-m l c θ̇², m g l c).
cat > "$scratch/cart_pole.urdf" <<'URDF'
<robot name="cart_pole">
  <link name="world"/>
  <joint name="rail" type="prismatic"><parent link="world"/><child link="cart"/>
    <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="50" velocity="1"/></joint>
  <link name="cart"><inertial><mass value="1.5"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="hinge" type="continuous"><parent link="cart"/><child link="pole"/><axis xyz="0 -1 0"/></joint>
  <link name="pole"><inertial><origin xyz="0.6 0 0"/><mass value="0.4"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
</robot>
URDF
for engine in featherstone simbody; do
out=$("$info" "$scratch/cart_pole.urdf" --q 0.2,0.7 --qdot -0.7,1.3 --engine $engine) || fail "urdf_info on the cart-pole exited $?"
printf '%s\n' "$out" | grep -q "1 rail prismatic parent world child cart axis (1, 0, 0) limits \[-1, 1\]" || fail "rail line: $out"
printf '%s\n' "$out" | grep -q "dynamics by the $engine engine" || fail "engine line: $out"
rows=$(printf '%s\n' "$out" | awk '/^M\(q\):/{m=1; next} /^C\(q, qdot\)/{m=0; b=1; next} /^G\(q\):/{b=0} m||b {print $1, $2}')
printf '%s\n' "$rows" | awk -v th=0.7 -v dth=1.3 '
  BEGIN { mc = 1.5; m = 0.4; l = 0.6; g = 9.81; s = sin(th); c = cos(th)
          e[1] = mc + m; e[2] = -m * l * s; e[3] = e[2]; e[4] = m * l * l
          e[5] = -m * l * c * dth * dth; e[6] = m * g * l * c }
  { v[++k] = $1; v[++k] = $2 }
  END { if (k != 6) { print "expected 6 numbers, got " k; exit 1 }
        for (i = 1; i <= 6; ++i) { d = v[i] - e[i]; if (d < 0) d = -d
          if (d > 1e-12 * (1 + (e[i] < 0 ? -e[i] : e[i]))) { print "entry " i ": " v[i] " != " e[i]; exit 1 } } }' \
  || fail "urdf_info's cart-pole M and bias ($engine) differ from the closed form"
done

# A file as Drake writes it: an undeclared world, a <limit> with only an effort, a revolute joint
# without <limit>. It loads, with one warning line per convention naming the joint.
cat > "$scratch/acrobot.urdf" <<'URDF'
<robot name="acrobot">
  <link name="Link1"><inertial><origin xyz="0 0 -0.5"/><mass value="1"/><inertia ixx="0.083" iyy="0.083" izz="5e-7" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="ShoulderJoint" type="revolute"><child link="Link1"/><parent link="world"/><axis xyz="0 1 0"/><limit effort="0"/></joint>
  <link name="Link2"><inertial><origin xyz="0 0 -1"/><mass value="1"/><inertia ixx="0.33" iyy="0.33" izz="5e-7" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="ElbowJoint" type="revolute"><parent link="Link1"/><child link="Link2"/><axis xyz="0 1 0"/><origin xyz="0 0.15 -1"/></joint>
</robot>
URDF
err=$("$info" "$scratch/acrobot.urdf" 2>&1 >/dev/null) || fail "urdf_info refused the Drake-style acrobot: $err"
[ "$(printf '%s\n' "$err" | grep -c '^warning: ')" -eq 3 ] || fail "expected 3 warnings: $err"
printf '%s\n' "$err" | grep -q "acrobot.urdf:3: joint 'ShoulderJoint': parent link 'world' is not declared" || fail "world warning: $err"
printf '%s\n' "$err" | grep -q "acrobot.urdf:5: joint 'ElbowJoint': no <limit>: taken as unlimited" || fail "limit warning: $err"

out=$("$info" "$models/three_link_arm.urdf") || fail "urdf_info on the 3-joint arm exited $?"
printf '%s\n' "$out" | grep -q "3 joints" || fail "3 joints"
printf '%s\n' "$out" | grep -q "3 wrist_pitch revolute parent forearm child wrist axis (0, -1, 0) limits \[-2.2688999999999999, 2.2688999999999999\]" \
  || fail "wrist line: $out"
printf '%s\n' "$out" | grep -q -- "- tool fixed parent wrist child tool_tip" || fail "fixed joint line"

expect_error() {  # expect_error BIN PATTERN ARGS...
  local bin=$1 pattern=$2; shift 2
  local err rc
  err=$("$bin" "$@" 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "$* exited $rc, expected 2 ($err)"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "$*: expected one line, got: $err"
  printf '%s\n' "$err" | grep -q -- "$pattern" || fail "$*: '$err' does not name '$pattern'"
}
expect_error "$info" "$scratch/none.urdf: cannot open" "$scratch/none.urdf"
expect_error "$info" "unknown engine 'mujoco' (valid: simbody, featherstone)" "$models/scorbot_2link.urdf" --engine mujoco
expect_error "$info" "\-\-q has 2 values, the robot has 3 joints" "$models/three_link_arm.urdf" --q 1,2
expect_error "$info" "\-\-q: 'nan' is not a finite number" "$models/scorbot_2link.urdf" --q nan,0
expect_error "$info" "$models: is a folder, not a URDF file" "$models"
printf '<robot name="r">\n<link name="world"/>\n<joint name="j" type="floating"><parent link="world"/><child link="a"/></joint>\n<link name="a"/>\n</robot>\n' > "$scratch/floating.urdf"
expect_error "$info" "joint 'j': type 'floating' is not supported" "$scratch/floating.urdf"

# --- urdf_tracking ---------------------------------------------------------------------------
run=$("$tracking" --urdf "$models/three_link_arm.urdf" --trajectory waypoints --amplitude 0.02 --duration 2 \
      --out "$scratch/run") || fail "urdf_tracking exited $?: $run"
printf '%s\n' "$run" | grep -q "actuators and gains: $models/three_link_arm.yaml" || fail "setup line: $run"
printf '%s\n' "$run" | grep -q "dynamics: featherstone engine" || fail "default engine line: $run"
simbody=$("$tracking" --urdf "$models/three_link_arm.urdf" --duration 0.2 \
          --engine simbody --out "$scratch/simbody") || fail "urdf_tracking --engine simbody exited $?: $simbody"
printf '%s\n' "$simbody" | grep -q "dynamics: simbody engine" || fail "engine line: $simbody"
for joint in shoulder elbow wrist_pitch; do
  printf '%s\n' "$run" | grep -q "$joint *RMS error" || fail "no RMS line for $joint: $run"
done
for f in log.csv controller.dot; do [ -s "$scratch/run/$f" ] || fail "missing $f"; done
head -1 "$scratch/run/log.csv" | grep -q "^t,q1,q2,q3,qd1,qd2,qd3," || fail "log header: $(head -1 "$scratch/run/log.csv")"
if command -v gnuplot >/dev/null; then [ -s "$scratch/run/errors.png" ] || fail "missing errors.png"; fi

# The robot's file beside its URDF: --print-params writes what is in force; that file read back
# gives the same run, an edited one changes it, a bad one is named by file, line and key.
"$tracking" --urdf "$models/three_link_arm.urdf" --print-params >"$scratch/arm.yaml" || fail "--print-params failed"
grep -q "^    resistance_ohm: \[0.8294, 0.8294, 142.83893485534904\]" "$scratch/arm.yaml" || fail "the wrist's drive is not in force"
same=$("$tracking" --urdf "$models/three_link_arm.urdf" --params "$scratch/arm.yaml" --trajectory waypoints --amplitude 0.02 \
       --duration 2 --out "$scratch/same") || fail "run from the printed file failed"
[ "$(printf '%s\n' "$same" | grep "RMS error")" = "$(printf '%s\n' "$run" | grep "RMS error")" ] || fail "the printed file changed the run: $same"
sed 's/^  k1: \[300, 300, 300\]/  k1: [100, 100, 100]/' "$scratch/arm.yaml" >"$scratch/edited.yaml"
"$tracking" --urdf "$models/three_link_arm.urdf" --params "$scratch/edited.yaml" --print-params | grep -q "^  k1: \[100, 100, 100\]" \
  || fail "the edited k1 is not in force"
printf 'controller:\n  c1: [1, 2]\n' >"$scratch/short.yaml"
expect_error "$tracking" "$scratch/short.yaml:2: key 'controller.c1': has 2 entries, expected one per joint (3)" \
  --urdf "$models/three_link_arm.urdf" --params "$scratch/short.yaml" --out "$scratch/short"
[ ! -e "$scratch/short" ] || fail "a bad params file created the output folder"

expect_error "$tracking" "unknown variant 'AF_PID'" --urdf "$models/three_link_arm.urdf" --variant AF_PID --out "$scratch/a"
expect_error "$tracking" "unknown engine 'fast'" --urdf "$models/three_link_arm.urdf" --engine fast --out "$scratch/h"
expect_error "$tracking" "the circle is for the paper's planar 2-link arm" --urdf "$models/three_link_arm.urdf" \
  --trajectory circle --out "$scratch/b"
expect_error "$tracking" "$scratch/none.urdf: cannot open" --urdf "$scratch/none.urdf" --out "$scratch/c"
expect_error "$tracking" "has 3 joints, the nominal model" --urdf "$models/three_link_arm.urdf" \
  --nominal-urdf "$models/scorbot_2link.urdf" --out "$scratch/d"
# Numbers: a NaN, and text, named as they were written (not as a range with a 309-digit bound).
expect_error "$tracking" "\-\-duration: 'nan' is not a finite number" --urdf "$models/three_link_arm.urdf" \
  --duration nan --out "$scratch/e"
expect_error "$tracking" "\-\-duration: 'abc' is not a number" --urdf "$models/three_link_arm.urdf" \
  --duration abc --out "$scratch/f"
expect_error "$tracking" "\-\-frequency: '-1' must be > 0" --urdf "$models/three_link_arm.urdf" \
  --frequency -1 --out "$scratch/g"
for d in a b c d e f g h; do [ ! -e "$scratch/$d" ] || fail "--out $scratch/$d was created for a bad argument"; done
echo "urdf_cli: all checks passed"
