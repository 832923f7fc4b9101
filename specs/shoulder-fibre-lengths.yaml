# The default model with cited fibre lengths: each muscle's MuJoCo operating range is placed so that its
# normalized length L is its fibre length in optimal lengths (docs/spec.md, `fibre_length`), instead of
# spanning [0.75, 1.05] over the whole joint range. Written by tools/passive_muscle_lengths.py (--spec);
# the rule and its sources are in that file's docstring:
#   optimal_m            = the AMMR l_opt already cited in the muscle's volume source;
#   reference_normalized = the normalized fibre length of the muscle's peer elements at our reference pose
#                          (their mean for a merged muscle): MoBL-ARMS elements (anatomy/mobl_peer.py
#                          MOBL_ELEMENTS) on their own MyoArm path at qpos 0, Seth 2019 elements
#                          (anatomy/seth_peer.py SETH_ELEMENTS) on their own path placed on our bones, each
#                          with its own l_opt, tendon slack length and pennation (rigid tendon).
# Platysma has no peer and keeps the joint-range convention. Everything else is specs/shoulder.yaml's.
# Not part of `make models`: with the spec's passive curve (fpmax 1.3, lmax 1.6, MuJoCo's) the same L gives
# about ten times the peers' passive force (coordination report passivemuscle-s9).
extends: shoulder.yaml
name: shoulder-fibre-lengths
modify:
  muscles:
    - name: deltoid_clavicular_r
      fibre_length:
        optimal_m: 0.14025
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.14025 m (as in this muscle's volume source)"
        reference_normalized: 1.2459
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: DELT1: l_opt 0.0976 m, l_s 0.0930 m, pennation 0.384 rad, path 0.2090 m -> 1.2459; computed by tools/passive_muscle_lengths.py"
    - name: deltoid_acromial_anterior_r
      fibre_length:
        optimal_m: 0.132
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.132 m (as in this muscle's volume source)"
        reference_normalized: 0.9693
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: DELT2: l_opt 0.1078 m, l_s 0.1095 m, pennation 0.262 rad, path 0.2102 m -> 0.9693; computed by tools/passive_muscle_lengths.py"
    - name: deltoid_acromial_posterior_r
      fibre_length:
        optimal_m: 0.132
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.132 m (as in this muscle's volume source)"
        reference_normalized: 0.9693
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: DELT2: l_opt 0.1078 m, l_s 0.1095 m, pennation 0.262 rad, path 0.2102 m -> 0.9693; computed by tools/passive_muscle_lengths.py"
    - name: deltoid_spinal_r
      fibre_length:
        optimal_m: 0.1155
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.1155 m (as in this muscle's volume source)"
        reference_normalized: 0.9062
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: DELT3: l_opt 0.1367 m, l_s 0.0380 m, pennation 0.314 rad, path 0.1545 m -> 0.9062; computed by tools/passive_muscle_lengths.py"
    - name: supraspinatus_r
      fibre_length:
        optimal_m: 0.047
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.047 m (as in this muscle's volume source)"
        reference_normalized: 1.1819
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: SUPSP: l_opt 0.0682 m, l_s 0.0395 m, pennation 0.122 rad, path 0.1197 m -> 1.1819; computed by tools/passive_muscle_lengths.py"
    - name: infraspinatus_r
      fibre_length:
        optimal_m: 0.065
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.065 m (as in this muscle's volume source)"
        reference_normalized: 0.9951
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: INFSP: l_opt 0.0755 m, l_s 0.0308 m, pennation 0.332 rad, path 0.1018 m -> 0.9951; computed by tools/passive_muscle_lengths.py"
    - name: subscapularis_superior_r
      fibre_length:
        optimal_m: 0.08
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.08 m (as in this muscle's volume source)"
        reference_normalized: 0.9442
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: SUBSC: l_opt 0.0873 m, l_s 0.0330 m, pennation 0.349 rad, path 0.1098 m -> 0.9442; computed by tools/passive_muscle_lengths.py"
    - name: subscapularis_middle_r
      fibre_length:
        optimal_m: 0.08
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.08 m (as in this muscle's volume source)"
        reference_normalized: 0.9442
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: SUBSC: l_opt 0.0873 m, l_s 0.0330 m, pennation 0.349 rad, path 0.1098 m -> 0.9442; computed by tools/passive_muscle_lengths.py"
    - name: subscapularis_inferior_r
      fibre_length:
        optimal_m: 0.08
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.08 m (as in this muscle's volume source)"
        reference_normalized: 0.9442
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: SUBSC: l_opt 0.0873 m, l_s 0.0330 m, pennation 0.349 rad, path 0.1098 m -> 0.9442; computed by tools/passive_muscle_lengths.py"
    - name: teres_minor_r
      fibre_length:
        optimal_m: 0.07
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.07 m (as in this muscle's volume source)"
        reference_normalized: 0.8376
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: TMIN: l_opt 0.0741 m, l_s 0.0713 m, pennation 0.419 rad, path 0.1256 m -> 0.8376; computed by tools/passive_muscle_lengths.py"
    - name: teres_major_r
      fibre_length:
        optimal_m: 0.1
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.1 m (as in this muscle's volume source)"
        reference_normalized: 0.7984
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: TMAJ: l_opt 0.1624 m, l_s 0.0200 m, pennation 0.279 rad, path 0.1417 m -> 0.7984; computed by tools/passive_muscle_lengths.py"
    - name: pectoralis_major_clavicular_r
      fibre_length:
        optimal_m: 0.12
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.12 m (as in this muscle's volume source)"
        reference_normalized: 1.0984
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: PECM1: l_opt 0.1442 m, l_s 0.0028 m, pennation 0.297 rad, path 0.1555 m -> 1.0984; computed by tools/passive_muscle_lengths.py"
    - name: pectoralis_major_sternocostal_r
      fibre_length:
        optimal_m: 0.12
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.12 m (as in this muscle's volume source)"
        reference_normalized: 0.6026
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: PECM2: l_opt 0.1385 m, l_s 0.0890 m, pennation 0.454 rad, path 0.1640 m -> 0.6970; PECM3: l_opt 0.1385 m, l_s 0.1320 m, pennation 0.436 rad, path 0.1711 m -> 0.5083 (mean of the elements); computed by tools/passive_muscle_lengths.py"
    - name: latissimus_dorsi_r
      fibre_length:
        optimal_m: 0.14
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.14 m (as in this muscle's volume source)"
        reference_normalized: 0.7117
        reference_source: "MoBL-ARMS 4.1 (Holzbaur et al. 2005; pyomeca/biobuddy examples/models/MOBL_ARMS_41.osim, commit 3f598b39), its path in myo-sim's MyoArm (PyPI myo-sim 0.2.4) at qpos 0, rigid tendon and constant-thickness pennation: LAT1: l_opt 0.2540 m, l_s 0.1200 m, pennation 0.436 rad, path 0.2604 m -> 0.6960; LAT2: l_opt 0.2324 m, l_s 0.1765 m, pennation 0.332 rad, path 0.3056 m -> 0.6441; LAT3: l_opt 0.2789 m, l_s 0.1403 m, pennation 0.367 rad, path 0.3383 m -> 0.7952 (mean of the elements); computed by tools/passive_muscle_lengths.py"
    - name: pectoralis_minor_r
      fibre_length:
        optimal_m: 0.08
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.08 m (as in this muscle's volume source)"
        reference_normalized: 0.7022
        reference_source: "Seth et al. 2019 (Front Neurorobot 13:90; opensim-core OpenSim/Tests/shared/ThoracoscapularShoulderModel.osim, commit 0435b081), its path placed on our bones at the reference (anatomy/seth_peer.py), rigid tendon and constant-thickness pennation: PectoralisMinor: l_opt 0.1183 m, l_s 0.0320 m, pennation 0.000 rad, path 0.1151 m -> 0.7022; computed by tools/passive_muscle_lengths.py"
    - name: serratus_anterior_superior_r
      fibre_length:
        optimal_m: 0.073
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.073 m (as in this muscle's volume source)"
        reference_normalized: 0.649
        reference_source: "Seth et al. 2019 (Front Neurorobot 13:90; opensim-core OpenSim/Tests/shared/ThoracoscapularShoulderModel.osim, commit 0435b081), its path placed on our bones at the reference (anatomy/seth_peer.py), rigid tendon and constant-thickness pennation: SerratusAnterior_S: l_opt 0.0945 m, l_s 0.0000 m, pennation 0.000 rad, path 0.0613 m -> 0.6490; computed by tools/passive_muscle_lengths.py"
    - name: serratus_anterior_middle_r
      fibre_length:
        optimal_m: 0.073
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.073 m (as in this muscle's volume source)"
        reference_normalized: 0.9062
        reference_source: "Seth et al. 2019 (Front Neurorobot 13:90; opensim-core OpenSim/Tests/shared/ThoracoscapularShoulderModel.osim, commit 0435b081), its path placed on our bones at the reference (anatomy/seth_peer.py), rigid tendon and constant-thickness pennation: SerratusAnterior_M: l_opt 0.1538 m, l_s 0.0120 m, pennation 0.000 rad, path 0.1514 m -> 0.9062; computed by tools/passive_muscle_lengths.py"
    - name: serratus_anterior_inferior_r
      fibre_length:
        optimal_m: 0.073
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.073 m (as in this muscle's volume source)"
        reference_normalized: 1.0503
        reference_source: "Seth et al. 2019 (Front Neurorobot 13:90; opensim-core OpenSim/Tests/shared/ThoracoscapularShoulderModel.osim, commit 0435b081), its path placed on our bones at the reference (anatomy/seth_peer.py), rigid tendon and constant-thickness pennation: SerratusAnterior_I: l_opt 0.1587 m, l_s 0.0000 m, pennation 0.000 rad, path 0.1667 m -> 1.0503; computed by tools/passive_muscle_lengths.py"
    - name: levator_scapulae_r
      fibre_length:
        optimal_m: 0.1
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.1 m (as in this muscle's volume source)"
        reference_normalized: 0.6181
        reference_source: "Seth et al. 2019 (Front Neurorobot 13:90; opensim-core OpenSim/Tests/shared/ThoracoscapularShoulderModel.osim, commit 0435b081), its path placed on our bones at the reference (anatomy/seth_peer.py), rigid tendon and constant-thickness pennation: LevatorScapulae: l_opt 0.1578 m, l_s 0.0190 m, pennation 0.000 rad, path 0.1165 m -> 0.6181; computed by tools/passive_muscle_lengths.py"
    - name: rhomboid_minor_r
      fibre_length:
        optimal_m: 0.068
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.068 m (as in this muscle's volume source)"
        reference_normalized: 0.5857
        reference_source: "Seth et al. 2019 (Front Neurorobot 13:90; opensim-core OpenSim/Tests/shared/ThoracoscapularShoulderModel.osim, commit 0435b081), its path placed on our bones at the reference (anatomy/seth_peer.py), rigid tendon and constant-thickness pennation: Rhomboideus_S: l_opt 0.0986 m, l_s 0.0150 m, pennation 0.000 rad, path 0.0728 m -> 0.5857; computed by tools/passive_muscle_lengths.py"
    - name: rhomboid_major_r
      fibre_length:
        optimal_m: 0.068
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.068 m (as in this muscle's volume source)"
        reference_normalized: 0.6317
        reference_source: "Seth et al. 2019 (Front Neurorobot 13:90; opensim-core OpenSim/Tests/shared/ThoracoscapularShoulderModel.osim, commit 0435b081), its path placed on our bones at the reference (anatomy/seth_peer.py), rigid tendon and constant-thickness pennation: Rhomboideus_I: l_opt 0.1152 m, l_s 0.0280 m, pennation 0.000 rad, path 0.1008 m -> 0.6317; computed by tools/passive_muscle_lengths.py"
    - name: trapezius_descending_r
      fibre_length:
        optimal_m: 0.1
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.1 m (as in this muscle's volume source)"
        reference_normalized: 1.0903
        reference_source: "Seth et al. 2019 (Front Neurorobot 13:90; opensim-core OpenSim/Tests/shared/ThoracoscapularShoulderModel.osim, commit 0435b081), its path placed on our bones at the reference (anatomy/seth_peer.py), rigid tendon and constant-thickness pennation: TrapeziusClavicle_S: l_opt 0.1127 m, l_s 0.0270 m, pennation 0.000 rad, path 0.1499 m -> 1.0903; computed by tools/passive_muscle_lengths.py"
    - name: trapezius_transverse_r
      fibre_length:
        optimal_m: 0.1
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.1 m (as in this muscle's volume source)"
        reference_normalized: 1.1006
        reference_source: "Seth et al. 2019 (Front Neurorobot 13:90; opensim-core OpenSim/Tests/shared/ThoracoscapularShoulderModel.osim, commit 0435b081), its path placed on our bones at the reference (anatomy/seth_peer.py), rigid tendon and constant-thickness pennation: TrapeziusScapula_S: l_opt 0.1127 m, l_s 0.0270 m, pennation 0.000 rad, path 0.1416 m -> 1.0171; TrapeziusScapula_M: l_opt 0.0832 m, l_s 0.0320 m, pennation 0.000 rad, path 0.1305 m -> 1.1842 (mean of the elements); computed by tools/passive_muscle_lengths.py"
    - name: trapezius_ascending_r
      fibre_length:
        optimal_m: 0.1
        optimal_source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data), l_opt 0.1 m (as in this muscle's volume source)"
        reference_normalized: 1.1223
        reference_source: "Seth et al. 2019 (Front Neurorobot 13:90; opensim-core OpenSim/Tests/shared/ThoracoscapularShoulderModel.osim, commit 0435b081), its path placed on our bones at the reference (anatomy/seth_peer.py), rigid tendon and constant-thickness pennation: TrapeziusScapula_I: l_opt 0.1264 m, l_s 0.0350 m, pennation 0.000 rad, path 0.1769 m -> 1.1223; computed by tools/passive_muscle_lengths.py"
