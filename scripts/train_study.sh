#!/usr/bin/env bash
# Train the whole offline study by one recipe (issue 32): the five DeepIPCv2 variants of the paper's Tables 3
# and 4, two training seeds each, in two stages, every run resumable. One command on any machine:
#
#   bash scripts/train_study.sh                    # CPU: one run after another, one thread each, resumable
#   DEVICE=cuda JOBS=8 bash scripts/train_study.sh # a GPU machine: 8 runs at once on the one GPU
#
# The recipe (the bundled seg_both's, checkpoints/README.md):
#   stage 1: 8 epochs on the recovery data (preset campus-v2, seed 0);
#   stage 2: 10 epochs on the campus data with the online test's situations staged on the training routes
#            (preset campus, seed 0), warm-started from stage 1's epoch 8 (ipclab train --init);
#   waypoint labels: the recorded odometry 1, 2 and 3 s ahead, as in the paper's published data;
#   lite network, batch 10, AdamW lr 1e-4, MGN, float32, the command MLPs' last bias starting at 0.5
#   (--control-bias 0.5: steering 0, their ReLUs alive; with PyTorch's default, segdep_both's straight head
#   died in its first epoch and stayed at steering -1); stage 2 keeps a copy of every epoch from 5 on
#   (epoch-NN.pt), and the epoch is chosen on the online-validation area by its MLP's drives
#   (python -m ipclab.study.epochs: 18 drives an epoch, the fewest interventions per km, then the smaller
#   RMS offset; RUN/stage2/selected.pt).
#
# The camera-LiDAR baselines (the paper's Table 5 comparison): late fusion, TransFuser as its authors built it
# (reading the wheel speeds) and TransFuser without its speed input (--no-speed-input: the remedy for a
# cloned policy's speed confusion, Codevilla et al. 2019), each 18 epochs (the variants' budget) on the campus
# data recorded with the front camera (preset campus --camera, seed 0), their authors' PIDs and gains, every
# epoch from 13 on kept and the epoch chosen on the online-validation area by the same rule.
#
# What it costs (measured on the project's 2-core AVX2 CPU, ipclab 0.2, one thread, beside other jobs):
#   data: campus-v2 about 20 minutes, campus about 20 minutes (--workers N divides it);
#   projection cache, once per data set and input set: about 20-30 minutes on one core;
#   a two-view epoch of stage 1 (14,732 training + 4,931 validation samples): about 10-15 minutes, so a run
#   of 18 epochs about 4 hours and the whole set (10 runs) about 40 core-hours, one-view variants less.
#   On a GPU the network's step is no longer the cost: expect the data (sim and projection caches, CPU-bound,
#   JOBS processes side by side) to dominate, about an hour on a 16-core machine; not yet measured there.
#
# Environment: DEVICE (cpu), JOBS (1), SEEDS ("0 1"), VARIANTS (all five), PYTHON_THREADS (1), DATA (data),
# OUT (runs/study), BASELINES (1; 0 skips them). Everything already done is skipped; a killed run resumes
# where it stopped. (The stage-1 runs under checkpoints/training/*_recovery_seed*/ started from PyTorch's
# default head init, not this recipe's, so every variant's stage 1 is trained again, seg_both's too.)
set -euo pipefail
cd "$(dirname "$0")/.."

DEVICE=${DEVICE:-cpu}
JOBS=${JOBS:-1}
SEEDS=${SEEDS:-"0 1"}
VARIANTS=${VARIANTS-"seg_both segdep_both dep_both seg_front seg_bev"}  # empty: none
DATA=${DATA:-data}
OUT=${OUT:-runs/study}
export OMP_NUM_THREADS=${PYTHON_THREADS:-1}
STAGE1_EPOCHS=8
STAGE2_EPOCHS=10
FIRST_KEPT=5
STAGE1_PRESET=${STAGE1_PRESET:-campus-v2}  # a smoke test of this script: STAGE1_PRESET=tiny STAGE2_PRESET=tiny
STAGE2_PRESET=${STAGE2_PRESET:-campus}
SELECT=${SELECT:-1}  # 0: keep the epochs but choose none (the choice drives 18 routes an epoch)

simulate() {  # preset folder: records what is missing (a finished recording is skipped), else nothing
    ipclab simulate --preset "$1" --seed 0 --out "$DATA/$2" --workers "$JOBS" --quiet
}

inputs_of() { case $1 in seg_*) echo seg ;; segdep_*) echo segdep ;; dep_*) echo dep ;; esac; }
views_of() { echo "${1##*_}"; }

train_stage() {  # run-folder data epochs init-or-empty variant seed
    local run=$1 data=$2 epochs=$3 init=$4 variant=$5 seed=$6
    local common=(--data "$data" --out "$run" --epochs "$epochs" --device "$DEVICE" --quiet)
    if [ -f "$run/last.pt" ]; then
        ipclab train "${common[@]}" --resume
    else
        mkdir -p "$(dirname "$run")"
        local args=(--inputs "$(inputs_of "$variant")" --views "$(views_of "$variant")" --preset lite
                    --seed "$seed" --control-bias 0.5)
        [ -n "$init" ] && args+=(--init "$init")
        ipclab train "${common[@]}" "${args[@]}"
    fi
}

one_run() {  # variant seed
    local variant=$1 seed=$2 run="$OUT/${1}_seed$2"
    mkdir -p "$run"
    cat > "$run/command.txt" <<EOF
# $variant, training seed $seed, by the study's one recipe (scripts/train_study.sh)
stage1: ipclab train --data $DATA/campus_v2 --out $run/stage1 --inputs $(inputs_of "$variant") --views $(views_of "$variant") --preset lite --epochs $STAGE1_EPOCHS --seed $seed --control-bias 0.5
stage2: ipclab train --data $DATA/campus --out $run/stage2 --inputs $(inputs_of "$variant") --views $(views_of "$variant") --preset lite --epochs $STAGE2_EPOCHS --seed $seed --control-bias 0.5 --init $run/stage1/last.pt (one epoch at a time; epochs from $FIRST_KEPT kept as epoch-NN.pt)
data: ipclab simulate --preset campus-v2 --seed 0 --out $DATA/campus_v2; ipclab simulate --preset campus --seed 0 --out $DATA/campus
seed: $seed
network: lite
device: $DEVICE
EOF
    train_stage "$run/stage1" "$DATA/campus_v2" "$STAGE1_EPOCHS" "" "$variant" "$seed"
    # stage 2 one epoch at a time, so that every epoch from FIRST_KEPT on keeps its weights for selection
    for epoch in $(seq 1 "$STAGE2_EPOCHS"); do
        local done=0
        [ -f "$run/stage2/last.pt" ] && done=$(python -c "
import sys; from ipclab.deepipcv2.training import load_checkpoint; print(load_checkpoint(sys.argv[1]).epoch)
" "$run/stage2/last.pt")
        if [ "$done" -ge "$epoch" ]; then  # done; a copy a kill cut off is made again while it is last.pt
            if [ "$done" -eq "$epoch" ] && [ "$epoch" -ge "$FIRST_KEPT" ] && \
                    [ ! -f "$run/stage2/epoch-$(printf %02d "$epoch").pt" ]; then
                cp "$run/stage2/last.pt" "$run/stage2/epoch-$(printf %02d "$epoch").pt"
            fi
            continue
        fi
        train_stage "$run/stage2" "$DATA/campus" "$epoch" "$run/stage1/last.pt" "$variant" "$seed"
        if [ "$epoch" -ge "$FIRST_KEPT" ]; then
            cp "$run/stage2/last.pt" "$run/stage2/epoch-$(printf %02d "$epoch").pt"
        fi
    done
    if [ "$SELECT" = 1 ]; then
        python -m ipclab.study.epochs --run "$run/stage2" --quiet
        echo "$variant seed $seed: trained and its epoch chosen ($run/stage2/selected.pt)"
    else
        echo "$variant seed $seed: trained, its epochs kept ($run/stage2/epoch-NN.pt)"
    fi
}

one_baseline() {  # name seed: latefusion, transfuser or transfuser-nospeed
    local name=$1 seed=$2 run="$OUT/${1}_seed$2"
    local model=${name%-nospeed} extra=()
    [ "$name" = transfuser-nospeed ] && extra=(--no-speed-input)
    mkdir -p "$run"
    {
        echo "# $name, training seed $seed, by the study's one recipe (scripts/train_study.sh)"
        echo "train: ipclab train --model $model --data $DATA/campus_cam --out $run --preset lite --epochs 18 --seed $seed ${extra[*]}"
        echo "data: ipclab simulate --preset campus --seed 0 --camera --out $DATA/campus_cam"
        echo "seed: $seed"
        echo "network: lite"
        echo "device: $DEVICE"
    } > "$run/command.txt"
    for epoch in $(seq 1 18); do
        local done=0
        [ -f "$run/last.pt" ] && done=$(python -c "
import sys; from ipclab.baselines.train import read_baseline_state; print(read_baseline_state(sys.argv[1])['epoch'])
" "$run/last.pt")
        if [ "$done" -ge "$epoch" ]; then  # done; a copy a kill cut off is made again while it is last.pt
            if [ "$done" -eq "$epoch" ] && [ "$epoch" -ge 13 ] && \
                    [ ! -f "$run/epoch-$(printf %02d "$epoch").pt" ]; then
                cp "$run/last.pt" "$run/epoch-$(printf %02d "$epoch").pt"
            fi
            continue
        fi
        if [ -f "$run/last.pt" ]; then
            ipclab train --model "$model" --data "$DATA/campus_cam" --out "$run" --epochs "$epoch" \
                --device "$DEVICE" --quiet --resume
        else
            ipclab train --model "$model" --data "$DATA/campus_cam" --out "$run" --epochs "$epoch" \
                --device "$DEVICE" --quiet --preset lite --seed "$seed" "${extra[@]}"
        fi
        if [ "$epoch" -ge 13 ]; then
            cp "$run/last.pt" "$run/epoch-$(printf %02d "$epoch").pt"
        fi
    done
    if [ "$SELECT" = 1 ]; then
        python -m ipclab.study.epochs --run "$run" --mode blend --quiet
        echo "$name seed $seed: trained and its epoch chosen ($run/selected.pt)"
    else
        echo "$name seed $seed: trained, its epochs kept ($run/epoch-NN.pt)"
    fi
}

simulate "$STAGE1_PRESET" campus_v2
simulate "$STAGE2_PRESET" campus
export -f one_run one_baseline train_stage inputs_of views_of
export DEVICE DATA OUT STAGE1_EPOCHS STAGE2_EPOCHS FIRST_KEPT SELECT
for seed in $SEEDS; do for variant in $VARIANTS; do echo "$variant $seed"; done; done |
    xargs -r -P "$JOBS" -L 1 bash -c 'set -euo pipefail; one_run "$0" "$1"'
if [ "${BASELINES:-1}" = 1 ]; then
    ipclab simulate --preset "$STAGE2_PRESET" --seed 0 --camera --out "$DATA/campus_cam" --workers "$JOBS" --quiet
    for seed in $SEEDS; do for name in latefusion transfuser transfuser-nospeed; do echo "$name $seed"; done; done |
        xargs -r -P "$JOBS" -L 1 bash -c 'set -euo pipefail; one_baseline "$0" "$1"'
fi
