# shoulder-build default model: the human shoulder complex (thorax, clavicle, scapula, humerus),
# 9 ligaments (the paper's 7, the conoid, the costoclavicular) and 20 muscles (25 strands) per side and
# bone contacts, after the paper "Construction of Musculoskeletal Simulation for Shoulder Complex with
# Ligaments and Its Validation via Model Predictive Control". Right side described; the compiler mirrors it.
#
# Frames: every bone frame is the MoBL-ARMS (Holzbaur 2005) frame as used by myo-sim: x anterior,
# y up, z to the right. Source ids in `source:` strings:
#   MS   = PyPI myo-sim, myo_sim/models/arm/assets/myoarm_r_{chain,tendon}.xml and
#          torso/assets/myotorso_chain.xml (MoBL paths converted to MuJoCo); site names as there
#   WU   = pyomeca/biobuddy examples/models/Wu_Shoulder_Model_via_points (Wu 2016, MoBL frames)
#   SETH = opensim-core ThoracoscapularShoulderModel.osim (Seth et al. 2019, Front Neurorobot 13:90; commit 0435b081d),
#          for volume shares, the scapulothoracic and subscapularis attachments named so; shoulder-anatomy compares
#          the scapulothoracic moment arms with its paths (runtime anatomy/seth_peer.py)
#   AMMR = AnyBody/ammr Body/AAUHuman/Arm/ArmData1.1/ArmModelMuscleParameters.any (volumes in ml = cm3)
#   digitised = picked on the myo-sim meshes (nearest surface point to the named landmark)
#
# MERGING RULE (one rule for every muscle a source splits into elements: pectoralis major
# sternocostal = MS PECM2+PECM3, latissimus = MS LAT1-3, serratus = WU SRA1-3, rhomboid major =
# WU RMJ1+RMJ2, trapezius transverse = WU TRP2+TRP3): each attachment and via point is the
# arithmetic mean of the corresponding points of the elements (the paper puts every end "near the
# centre" of its attachment area, which the element mean approximates); where the elements use
# different wraps or side sites, those of the element with the largest source Fmax are kept.
# Every merged point was checked to stay on its bone (see the distances in the report).
# Elements that insert on another bone than the paper's table says are not merged in: the paper's
# descending trapezius inserts on the clavicle, so it is WU TRP1 alone, and TRP2 (acromion) goes to
# the transverse part with TRP3.
#
# Deltoid: MS keeps MoBL via points 17-43 mm off the bone (DELT1-P3, DELT2-P2/P3, DELT3-P2, muscle-bulk
# points; likewise PECM1-P3, 24 mm). A via fixed to the scapula holds the path in front of / behind the head
# however the humerus moves, which turns DELT1 into an extensor and DELT3 into a flexor past ~85 deg of
# flexion (MoBL artefact, measured by shoulder-anatomy). Here: the clavicular part wraps on the fitted head
# sphere humeral_head_r (the deltoid lies on the head and greater tuberosity through the subdeltoid bursa;
# the tuberosity's lateral apex is 24.0 mm from the fitted centre, inside r 24.2), the anterior strand of the
# acromial part on the head's anterolateral section humeral_head_anterolateral_r; the acromial part's
# posterior strand and the spinal part wrap the back of the head's sagittal section humeral_head_sagittal_r, the spinal part then over a via on the back of the
# head (its belly rests there); see each muscle's source for the reason and the exceptions to Ackland 2008. humerus_cyl_r (the paper's humerus cylinder, MS
# delt2hum_cylinder) is kept where MS uses it and where it can act (latissimus): MuJoCo disables a wrap
# when an end lies inside it, and the deltoid insertions lie inside the shaft radius. Infraspinatus and
# teres minor wrap on the humeral-head sphere humeral_head_r (fitted to the head, like MoBL's
# INFSP_and_TMIN_hum_head wrap), not on MS infsp_new_cylinder, which let both cut the head in flexion
# and internal rotation; latissimus leaves out MS TMAJ_LAThum_cylinder (r 7 mm, inside the bone). The
# other wraps are the MS ones of the supraspinatus, subscapularis, teres major and pectoral paths.
# Dropped: WU thorax ellipsoids (ThoraxSRA, ThoraxSRA2: no ellipsoid type; serratus keeps its two rib
# via points) and WU SpineCyl2/3 (rhomboids, lower trapezius: their straight lines enter no bone by more
# than 3.3 mm in the test poses).
#
# Attachment sites sit 2 mm outside their bone surface and via points at least 5 mm outside (moved
# along the surface normal where a source point lay closer or inside; each such site says so): a
# straight segment leaving a point on the surface at a shallow angle otherwise runs inside the bone.
#
# Volumes: AMMR cadaver volumes (AMMR 2.2 arm data, VU Amsterdam shoulder study) for 19 muscles; where AMMR lumps two of our muscles
# (rhomboids; trapezius scapular part), and where we split one of its muscles into strands (serratus anterior,
# subscapularis), the volume is split by the SETH Fmax*l_opt shares (SETH
# parameters come from the same DSEM data set, and Fmax*l_opt is proportional to volume at one k);
# pennation from the same AMMR entries. Platysma: estimate (see its source).
#
# World orientation: the compiler rotates nothing, MuJoCo gravity is -z. The thorax body gets
# euler_deg [90, 0, 0], so MoBL y (up) -> world +z, MoBL x (anterior) -> world +x, MoBL z (right)
# -> world -y: the model faces +x, its right side is at -y, the left at +y. pos puts the thorax
# frame (at the sternal notch) 1.40 m above the floor, about standing shoulder height.

name: shoulder
mesh_dir: ../meshes

constants:
  k_stress_pa: 5.9e5          # paper: "59 Pa" [HALE2011650]; 59 N/cm2 is meant
  muscle_density_kg_m3: 1056
  bone_density_kg_m3: 1900

mesh_repair:
  weld_tolerance_m: 1.0e-9
  max_hole_edges: 200

mirror: {from: _r, to: _l}
reference_pose: reference

defaults:
  joint:
    damping: 1.05              # N m s/rad, MS class "myoarm" joint default
    armature: 1.0e-4           # kg m2, MS class "myoarm" joint default
  ligament:
    stiffness_n_per_m: 2.0e4
    # No damping: MuJoCo applies tendon damping at every length, so a damped ligament resisted
    # motion while slack (it must pull only when stretched). The joints' damping dissipates.
    slack_factor: 1.02
  muscle:
    pennation_deg: 0
    # MuJoCo muscle curve parameters as in the MS myoarm_muscle class (gainprm 0.75 1.05 -1 200 0.5 1.6 1.5 1.3 1.2, dynprm 0.01 0.04)
    hill: {range: [0.75, 1.05], lmin: 0.5, lmax: 1.6, vmax: 1.5, fpmax: 1.3, fvmax: 1.2, timeconst: [0.01, 0.04]}

bones:
  - name: thorax
    parent: world
    pos: [0, 0, 1.4]
    euler_deg: [90, 0, 0]      # MoBL y up -> world +z, x anterior -> world +x (see header)
    joint: {type: fixed}
    volume: false
    source: "MoBL thorax frame = MS body chest_r (myotorso_chain.xml); chest_r sits in MS torso at (0.02, 0.37, 0) with identity rotation"
    meshes:
      - file: thorax.stl
        pos: [0.008, -0.005, 0]   # MS torso_geom_13 at torso (0.028, 0.365, 0) minus chest_r (0.02, 0.37, 0)
        # myo-sim's thorax.stl carries a disc with an emblem in front of the sternum: not anatomy.
        # It is 19 of the file's 44 connected components, 15,774 of its 21,216 triangles (the disc,
        # 15,180, and 18 open panels of its drawing). The box (file coordinates, m) holds the disc's
        # bounding box with 5 mm to spare and no bone: the sternum and every rib reach behind x = 0.02.
        drop_components:
          - inside: {min: [0.02, -0.175, -0.06], max: [0.085, -0.04, 0.085]}
            reason: "emblem disc in front of the sternum, no bone (myo-sim thorax.stl)"
      # thoracic vertebrae: MS torso_geom_1..12 (torso pos minus chest_r pos; quats are z-rotations 2*atan2(qz, qw))
      - {file: thoracic1_s.stl, pos: [-0.048, 0.005, 0.0], euler_deg: [0, 0, -17.189]}
      - {file: thoracic2_s.stl, pos: [-0.052, -0.012, 0.0], euler_deg: [0, 0, -14.324]}
      - {file: thoracic3_s.stl, pos: [-0.056, -0.033, 0.0], euler_deg: [0, 0, -11.459]}
      - {file: thoracic4_s.stl, pos: [-0.0595, -0.056, 0.0], euler_deg: [0, 0, -8.594]}
      - {file: thoracic5_s.stl, pos: [-0.061, -0.078, 0.0], euler_deg: [0, 0, -5.73]}
      - {file: thoracic6_s.stl, pos: [-0.063, -0.1, 0.0], euler_deg: [0, 0, -3.438]}
      - {file: thoracic7_s.stl, pos: [-0.064, -0.121, 0.0], euler_deg: [0, 0, -3.438]}
      - {file: thoracic8_s.stl, pos: [-0.065, -0.147, 0.0], euler_deg: [0, 0, -2.292]}
      - {file: thoracic9_s.stl, pos: [-0.063, -0.172, 0.0], euler_deg: [0, 0, 5.73]}
      - {file: thoracic10_s.stl, pos: [-0.06, -0.199, 0.0], euler_deg: [0, 0, 8.594]}
      - {file: thoracic11_s.stl, pos: [-0.052, -0.224, 0.0], euler_deg: [0, 0, 11.459]}
      - {file: thoracic12_s.stl, pos: [-0.036, -0.251, 0.0], euler_deg: [0, 0, 22.918]}
      - {file: hat_cervical.stl, pos: [-0.025, -0.38, 0]}  # MS head neck body at torso head_attach (-0.005, -0.01, 0), minus chest_r
  - name: clavicle_r
    parent: thorax
    pos: [0.008335, 0.00693, 0.025465]
    joint: {type: ball, name: sternoclavicular_r, range_deg: 40, role: sternoclavicular}
    mass_kg: 0.156
    source: "SC centre = MS cervical_spine pos (-0.03634, 0.025, 0) + arm_attach_r (0.044675, -0.01807, 0.025465) in chest_r (MoBL has x 0.006325; MS value kept with the MS thorax-mesh offset); mass MS clavicle_r inertial"
    meshes:
      - {file: clavicle.stl}
  - name: scapula_r
    parent: clavicle_r
    pos: [-0.01433, 0.02007, 0.1355]
    joint: {type: ball, name: acromioclavicular_r, range_deg: 30, role: acromioclavicular}
    mass_kg: 0.70396
    source: "AC centre = MS body clavphant_r pos in clavicle_r (MoBL z 0.135535); mass MS scapula_r inertial"
    meshes:
      - {file: scapula.stl}
  - name: humerus_r
    parent: scapula_r
    pos: [-0.00955, -0.034, 0.009]
    joint: {type: ball, name: glenohumeral_r, range_deg: 150, role: glenohumeral}
    mass_kg: 1.99757
    source: "GH centre = MS body scapphant_r pos in scapula_r (= MoBL, WU, SETH); mass MS humerus_r inertial (MoBL upper-arm segment)"
    meshes:
      - {file: humerus.stl}

sites:
  - {name: deltoid_clavicular_origin_r, bone: clavicle_r, pos: [-0.01722, 0.014222, 0.103211], source: "digitised: clavicle.stl, anterior border at the centre of the lateral third (z 0.103 = middle of the mesh's lateral third, 0.082-0.123), the centre of the anterior deltoid's attachment (anterior border and upper surface of the lateral third of the clavicle: Gray's Anatomy, 41st ed., ch. 46); MS DELT1-P4 (-0.014, 0.01106, 0.08021) lies at z 0.080, medial of the lateral third [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: deltoid_clavicular_side1_r, bone: humerus_r, pos: [0.06, -0.01, -0.005], source: "chosen: anterior of the humeral head, selects the anterior side of humeral_head_r"}
  - {name: deltoid_clavicular_via1_r, bone: humerus_r, pos: [0.01623, -0.1033, -0.00412], source: "MS DELT1-P2"}
  - {name: deltoid_clavicular_insertion_r, bone: humerus_r, pos: [0.009803, -0.119019, 0.0071], source: "MS DELT1-P1 [lifted 1.5 mm to 2 mm outside the surface]"}
  - {name: deltoid_acromial_origin_r, bone: scapula_r, pos: [-0.010531, 0.000867, 0.006836], source: "MS DELT2-P4 (acromion lateral border) [lifted 1.4 mm to 2 mm outside the surface]"}
  - {name: deltoid_acromial_side1_r, bone: humerus_r, pos: [0.0424, 0.0, 0.0424], source: "chosen: anterolateral of the humeral head (45 deg between anterior and lateral, 60 mm out), over the greater tuberosity, where the anterior fibres of the acromial part lie on the head (through the subdeltoid bursa); it lies in the wrap plane of humeral_head_anterolateral_r and selects its anterolateral side. On the head sphere humeral_head_r this site had to choose between the two sides of a plane through the sphere centre, and that plane turned from frontal (lateral route, arm at the side) to anteromedial/posterolateral within 5 deg of flexion, so the path flipped from behind the head to its front between 5 and 10 deg (measured: -15.7 to +21.0 mm)"}
  - {name: deltoid_acromial_posterior_origin_r, bone: scapula_r, pos: [-0.0323, 0.0, 0.011], source: "digitised: scapula.stl, lateral border of the acromion at the centre of the posterior half of the acromial part's attachment (the border runs from the anterior tip, x -0.003, to the acromial angle, x -0.042, where the spinal part begins: Gray's Anatomy, 41st ed., ch. 46; the centre of the anterior half, x -0.013, is 2 mm from MS DELT2-P4, which the anterior strand keeps), lifted about 2 mm lateral of the border"}
  - {name: deltoid_acromial_posterior_side1_r, bone: humerus_r, pos: [-0.046, 0.0386, 0.0], source: "chosen: behind the humeral head, 40 deg above the posterior direction, 60 mm out (only its direction in the sagittal plane counts on humeral_head_sagittal_r), selects the back of the head, round which the posterior acromial fibres and the spinal part pass, through 0-150 deg of flexion (both paths use it); a purely posterior or posterolateral site rotates below the line past 125 deg of flexion and flips the path to the front of the head (measured: -23 to +40 mm between 125 and 130 deg)"}
  - {name: deltoid_acromial_insertion_r, bone: humerus_r, pos: [0.005714, -0.136357, 0.007238], source: "MS DELT2-P1 (deltoid tuberosity) [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: deltoid_spinal_origin_r, bone: scapula_r, pos: [-0.0575, 0.001162, -0.024077], source: "MS DELT3-P1 (spine of the scapula) [lifted 2.1 mm to 2 mm outside the surface]"}
  - {name: deltoid_spinal_via1_r, bone: humerus_r, pos: [-0.021378, -0.01587, -0.009909], source: "where the posterior deltoid's belly rests on the back of the humeral head: the straight line from deltoid_spinal_origin_r to deltoid_spinal_insertion_r at the reference pose passes the humeral_head_r centre closest (33.0 mm) in the direction (-0.751, -0.506, -0.424), posteroinferomedial; the via lies on that ray 29 mm from the centre (the distance of the earlier via, which had MS DELT3-P2's bearing: straight behind the centre, on the abduction axis, so the part had no adductor arm with the arm at the side: +1.5 mm at 10 deg, Ackland -14); 9.2 mm from the nearest humerus.stl vertex"}
  - {name: deltoid_spinal_insertion_r, bone: humerus_r, pos: [0.001436, -0.075891, 0.011898], source: "MS DELT3-P3 [lifted 1.6 mm to 2 mm outside the surface]"}
  - {name: supraspinatus_origin_r, bone: scapula_r, pos: [-0.044317, -0.013451, -0.057654], source: "MS SUPSP-P3 [lifted 1.9 mm to 2 mm outside the surface]"}
  - {name: supraspinatus_side1_r, bone: humerus_r, pos: [0.002298, 0.008472, 0.028455], source: "MS SUPSP_ellipsoid_SUPSP_1_sidesite"}
  - {name: supraspinatus_insertion_r, bone: humerus_r, pos: [0.002663, 0.010872, 0.027782], source: "MS SUPSP-P1 [lifted 1.9 mm to 2 mm outside the surface]"}
  - {name: infraspinatus_origin_r, bone: scapula_r, pos: [-0.075369, -0.054019, -0.046353], source: "MS INFSP-P3 [lifted 2.3 mm to 2 mm outside the surface]"}
  - {name: infraspinatus_via1_r, bone: scapula_r, pos: [-0.048612, -0.039868, -0.009135], source: "MS INFSP-P2 [lifted 1.0 mm to 5 mm outside the surface]"}
  - {name: infraspinatus_side1_r, bone: humerus_r, pos: [-0.02012, 0.02083, 0.01693], source: "MS infsp_new_sidesite (posterosuperior of the head, 33 mm from the humeral_head_r centre; selects the posterior side of humeral_head_r)"}
  - {name: infraspinatus_insertion_r, bone: humerus_r, pos: [-0.009478, 0.004791, 0.026209], source: "MS INFSP-P1 [lifted 1.8 mm to 2 mm outside the surface]"}
  - {name: subscapularis_superior_origin_r, bone: scapula_r, pos: [-0.078935, -0.031195, -0.090187], source: "SETH Subscapularis3-P1 [-0.07879, -0.031271, -0.090268], Subscapularis_S's origin in the subscapular fossa [2.2 mm outside scapula.stl: moved along its normal to 2 mm outside]"}
  - {name: subscapularis_superior_insertion_r, bone: humerus_r, pos: [0.019948, -0.000196, -0.013471], source: "SETH Subscapularis3-P2 [0.018, -0.00023, -0.012], Subscapularis_S's insertion on the lesser tuberosity, lifted to 2 mm outside humerus.stl, then, 22.2 mm from the centre of humeral_head_r, moved 3.0 mm along that sphere's radius to 1 mm outside it, where MuJoCo wraps (it skips a wrap whose end lies inside the sphere; the fitted head sphere stands 4.0 mm proud of the tuberosity here): 5.0 mm off the bone"}
  - {name: subscapularis_middle_origin_r, bone: scapula_r, pos: [-0.083686, -0.054867, -0.074705], source: "SETH Subscapularis4-P1 [-0.08357, -0.054912, -0.074744], Subscapularis_M's origin in the subscapular fossa [2.1 mm outside scapula.stl: moved along its normal to 2 mm outside]"}
  - {name: subscapularis_middle_insertion_r, bone: humerus_r, pos: [0.013816, 0.001157, -0.018801], source: "SETH Subscapularis4-P2 [0.016391, 0.000958, -0.019435], Subscapularis_M's insertion on the lesser tuberosity, lifted to 2 mm outside humerus.stl, then, 25.0 mm from the centre of humeral_head_r, moved 0.2 mm along that sphere's radius to 1 mm outside it, where MuJoCo wraps (it skips a wrap whose end lies inside the sphere; the fitted head sphere stands 1.2 mm proud of the tuberosity here): 2.2 mm off the bone"}
  - {name: subscapularis_inferior_origin_r, bone: scapula_r, pos: [-0.096701, -0.097479, -0.084967], source: "SETH Subscapularis9-P1 [-0.095069, -0.097654, -0.08537], Subscapularis_I's origin in the subscapular fossa [3.7 mm outside scapula.stl: moved along its normal to 2 mm outside]"}
  - {name: subscapularis_inferior_insertion_r, bone: humerus_r, pos: [0.011259, -0.003101, -0.02026], source: "SETH Subscapularis9-P2 [0.010984, -0.003407, -0.019526], Subscapularis_I's insertion on the lesser tuberosity, lifted to 2 mm outside humerus.stl, then, 24.0 mm from the centre of humeral_head_r, moved 1.2 mm along that sphere's radius to 1 mm outside it, where MuJoCo wraps (it skips a wrap whose end lies inside the sphere; the fitted head sphere stands 2.0 mm proud of the tuberosity here): 3.0 mm off the bone"}
  - {name: subscapularis_head_side_r, bone: humerus_r, pos: [0.0268, 0.0041, -0.0108], source: "chosen: 30 mm from the humeral_head_r centre, anteromedial (over the lesser tuberosity): selects the anterior side of the head"}
  - {name: teres_minor_origin_r, bone: scapula_r, pos: [-0.097977, -0.079946, -0.053127], source: "MS TMIN-P3 [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: teres_minor_via1_r, bone: scapula_r, pos: [-0.098223, -0.080161, -0.044562], source: "MS TMIN-P2 [lifted 4.5 mm to 5 mm outside the surface]"}
  - {name: teres_minor_insertion_r, bone: humerus_r, pos: [-0.001226, -0.013633, 0.024367], source: "MS TMIN-P1 [lifted 3.0 mm (not 2) to 3 mm outside the surface, so that it lies outside humeral_head_r: 25.3 mm from its centre]"}
  - {name: teres_minor_side1_r, bone: humerus_r, pos: [-0.03, -0.03, 0.03], source: "chosen: posterolateral of the humeral head (toward the inferior facet of the greater tuberosity, where teres minor inserts; 49 mm from the humeral_head_r centre), selects the posterior side of humeral_head_r; the earlier posteroinferior site (-0.03, -0.03, 0.015) let the path switch to the medial side of the head at 120 deg flexion, a 30 mm longer route (178.3 vs 148.5 mm at 90 deg) and a 5.4 mm jump in the moment arm"}
  - {name: teres_major_origin_r, bone: scapula_r, pos: [-0.108033, -0.11033, -0.075439], source: "MS TMAJ-P4 [lifted 1.5 mm to 2 mm outside the surface]"}
  - {name: teres_major_via1_r, bone: scapula_r, pos: [-0.09541, -0.109088, -0.050408], source: "MS TMAJ-P3"}
  - {name: teres_major_side1_r, bone: humerus_r, pos: [-0.012915, -0.020848, -0.01108], source: "MS LAT_TMAJ2hh_sphere_TMAJ_2_sidesite"}
  - {name: teres_major_via2_r, bone: humerus_r, pos: [-0.006256, -0.049991, -0.015935], source: "MS TMAJ-P2"}
  - {name: teres_major_side2_r, bone: humerus_r, pos: [0.013402, -0.031598, 0.007202], source: "MS TMAJ_LAThum_cylinder_TMAJ_1_sidesite (moved in along the ray from the teres_lat_cyl_r centre from 121 mm to 22 mm: same side chosen)"}
  - {name: teres_major_insertion_r, bone: humerus_r, pos: [0.011534, -0.054201, -0.006818], source: "MS TMAJ-P1 [lifted 1.9 mm to 2 mm outside the surface]"}
  - {name: pectoralis_major_clavicular_origin_r, bone: clavicle_r, pos: [0.005004, 0.00056, 0.051555], source: "MS PECM1-P4 [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: pectoralis_major_clavicular_side1_r, bone: humerus_r, pos: [0.002594, -0.025289, -0.003943], source: "MS PEC1hh_ellipsoid_PECM1_2_sidesite"}
  - {name: pectoralis_major_clavicular_via1_r, bone: humerus_r, pos: [0.021052, -0.01996, 0.007935], source: "MS PECM1-P2"}
  - {name: pectoralis_major_clavicular_insertion_r, bone: humerus_r, pos: [0.013731, -0.04247, 0.009859], source: "MS PECM1-P1 [lifted 3.0 mm to 2 mm outside the surface]"}
  - {name: pectoralis_major_sternocostal_origin_r, bone: thorax, pos: [0.043201, -0.082696, 0.03009], source: "mean of MS PECM2-P4 and PECM3-P4 (sternum) [lifted 2.1 mm to 2 mm outside the surface]"}
  - {name: pectoralis_major_sternocostal_side1_r, bone: thorax, pos: [0.016248, -0.072452, 0.125748], source: "MS Thorax_ellipsoid_PECM2_3_sidesite (= PECM3 sidesite) (moved in along the ray from the thorax_sphere_r centre from 1386 mm to 95 mm: same side chosen)"}
  - {name: pectoralis_major_sternocostal_via1_r, bone: thorax, pos: [0.041705, -0.061695, 0.0932], source: "mean of MS PECM2-P3 and PECM3-P3"}
  - {name: pectoralis_major_sternocostal_via2_r, bone: humerus_r, pos: [0.018252, -0.042468, -0.001833], source: "mean of MS PECM2-P2 and PECM3-P2"}
  - {name: pectoralis_major_sternocostal_side2_r, bone: humerus_r, pos: [0.015856, -0.036944, 0.012156], source: "MS PEC12hum_cylinder_PECM2_1_sidesite (moved in along the ray from the pectoralis_cyl_r centre from 156 mm to 24 mm: same side chosen)"}
  - {name: pectoralis_major_sternocostal_insertion_r, bone: humerus_r, pos: [0.014603, -0.043311, 0.007073], source: "mean of MS PECM2-P1 and PECM3-P1 [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: latissimus_dorsi_origin_r, bone: thorax, pos: [-0.110795, -0.18312, 0.004262], source: "MS LAT1-P6, LAT2-P6, LAT3-P6 (spinous processes): their mean (-0.0796, -0.1847, 0.0087) lies 33 mm anterior of the spinous tips, in front of the down-sloping T9 spinous process, so the line to via1 ran 4.4 mm deep through T9/T10; moved posteriorly (1.6 mm up) to the nearest spinous-process surface (inferior face of the T9 tip, thoracic9_s.stl) [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: latissimus_dorsi_via1_r, bone: thorax, pos: [-0.109999, -0.153678, 0.039903], source: "mean of MS LAT1-P5, LAT2-P5, LAT3-P5, moved along its normal from 15.5 mm to 12 mm off the bone (via points stay within 15 mm)"}
  - {name: latissimus_dorsi_via2_r, bone: thorax, pos: [-0.110531, -0.126106, 0.076796], source: "mean of MS LAT1-P4, LAT2-P4, LAT3-P4 (over the rib angles), moved along its normal from 23.7 mm to 12 mm off the bone (via points stay within 15 mm)"}
  - {name: latissimus_dorsi_via3_r, bone: scapula_r, pos: [-0.087459, -0.083772, -0.032739], source: "mean of MS LAT1-P3, LAT2-P3, LAT3-P3 (over the inferior angle), moved along its normal from 16.0 mm to 12 mm off the bone (via points stay within 15 mm)"}
  - {name: latissimus_dorsi_via4_r, bone: humerus_r, pos: [-0.008295, -0.037317, -0.014314], source: "mean of MS LAT1-P2, LAT2-P2, LAT3-P2"}
  - {name: latissimus_dorsi_insertion_r, bone: humerus_r, pos: [0.012195, -0.038182, -0.006645], source: "mean of MS LAT1-P1, LAT2-P1, LAT3-P1 [lifted 1.8 mm to 2 mm outside the surface]"}
  - {name: pectoralis_minor_origin_r, bone: thorax, pos: [0.045968, -0.101184, 0.089268], source: "SETH PectoralisMinor3-P1 (0.047729, -0.10401, 0.091178), ribs 3-5 near their costal cartilages (Gray's Anatomy, 41st ed., ch. 53), which lies in the intercostal gap of the ribs-only thorax.stl: moved to 2 mm from the nearest rib surface (5.8 mm away) toward it; the earlier WU PMN point sat 33 mm higher, at the 2nd rib, which put the line above the coracoid's rotation axis and reversed its upward-rotation moment arm"}
  - {name: pectoralis_minor_insertion_r, bone: scapula_r, pos: [0.012892, -0.04305, -0.026008], source: "WU PMN scapula point (coracoid tip, = MS CORB-P1) [lifted 2.1 mm to 2 mm outside the surface]"}
  - {name: serratus_anterior_superior_origin_r, bone: thorax, pos: [-0.028727, -0.014984, 0.099114], source: "SETH SerratusAnterior12-P2 (-0.028461, -0.014528, 0.099347), the superior part's origin on ribs 1-2 [2.6 mm off thorax.stl: moved along its normal to 2 mm outside]"}
  - {name: serratus_anterior_superior_insertion_r, bone: scapula_r, pos: [-0.0488, 0.009092, -0.084295], source: "SETH SerratusAnterior12-P1 (-0.04851, 0.009, -0.08464), the costal surface of the superior angle [2.5 mm off scapula.stl: moved along its normal to 2 mm outside]"}
  - {name: serratus_anterior_middle_origin_r, bone: thorax, pos: [0.017877, -0.074455, 0.115999], source: "SETH SerratusAnterior7-P2 (0.016692, -0.076277, 0.114733), the middle part's origin on ribs 3-5 at the anterolateral chest wall [0.5 mm inside thorax.stl: lifted along its normal to 2 mm outside]"}
  - {name: serratus_anterior_middle_insertion_r, bone: scapula_r, pos: [-0.098618, -0.083961, -0.099161], source: "SETH SerratusAnterior7-P1 (-0.103118, -0.083084, -0.098597), the medial border between the superior and inferior angles; it lies 0.9 mm behind the border (1.7 mm thick there), so it was moved through it to 2 mm in front of the costal surface, the side the muscle approaches from (lifted behind, the line cut 3.0 mm through the border)"}
  - {name: serratus_anterior_inferior_origin_r, bone: thorax, pos: [0.000276, -0.17112, 0.138335], source: "SETH SerratusAnterior4-P2 (-0.000537, -0.170496, 0.148245), the inferior part's origin on ribs 6-9 [12.0 mm lateral of thorax.stl: moved along its normal to 2 mm outside]"}
  - {name: serratus_anterior_inferior_insertion_r, bone: scapula_r, pos: [-0.09796, -0.11149, -0.084426], source: "SETH SerratusAnterior4-P1 (-0.11355, -0.112207, -0.085518), the costal surface of the inferior angle; it lies 6 mm behind the angle (7.5 mm thick there), so it was moved through it to 2 mm in front of the costal surface, the side the muscle approaches from"}
  - {name: levator_scapulae_origin_r, bone: thorax, pos: [-0.035358, 0.118496, 0.030761], source: "SETH LevatorScapulae1-P1 (-0.03481, 0.121061, 0.03108), the posterior tubercles of the transverse processes of C1-C4 (Gray's Anatomy, 41st ed., ch. 43), on hat_cervical.stl [0.6 mm inside the surface: lifted along its normal to 2 mm outside]; WU LVS lay 27 mm lower, at the level of C5-C6, below the muscle's origin"}
  - {name: levator_scapulae_insertion_r, bone: scapula_r, pos: [-0.067647, 0.000672, -0.095654], source: "WU LVS scapula point (superior angle)"}
  - {name: rhomboid_minor_origin_r, bone: thorax, pos: [-0.074085, 0.041853, -0.00295], source: "SETH Rhomboideus1-P2 (-0.0733, 0.04018, -0.00204) on the C7 spinous process: rhomboid minor arises from the lower nuchal ligament and the spinous processes of C7 and T1 (Gray's Anatomy, 41st ed., ch. 46), which lie at y 0.002 (T1 tip, thoracic1_s.stl) to about 0.045 (C7, hat_cervical.stl) in this frame; the WU RMN point, at y 0.059 and 20 mm anterior of the spinous tips, lay above C7 [0.1 mm inside hat_cervical.stl: lifted along its normal to 2 mm outside]"}
  - {name: rhomboid_minor_insertion_r, bone: scapula_r, pos: [-0.078992, -0.013188, -0.100302], source: "WU RMN scapula point (medial border at the spine root) [lifted 0.1 mm to 2 mm outside the surface]"}
  - {name: rhomboid_major_origin_r, bone: thorax, pos: [-0.084592, -0.007257, 0.004327], source: "mean of WU RMJ1 and RMJ2 thorax points (T2-T5 spinous processes) [lifted 3.3 mm to 2 mm outside the surface]"}
  - {name: rhomboid_major_insertion_r, bone: scapula_r, pos: [-0.107955, -0.106534, -0.092808], source: "SETH Rhomboideus4-P2 (-0.106256, -0.106713, -0.092724), the medial border just above the inferior angle: rhomboid major inserts along the medial border from the root of the spine down to the inferior angle, most of its fibres into a tendinous arch near the angle (Gray's Anatomy, 41st ed., ch. 46); the WU RMJ1/RMJ2 mean sat 36 mm higher, mid-border, which left the line nearly through the AC upward-rotation axis [lifted 0.3 mm to 2 mm outside the surface]"}
  - {name: trapezius_descending_origin_r, bone: thorax, pos: [-0.05851, 0.096124, 0.001926], source: "WU TRP1 thorax point (nuchal ligament / cervical spinous processes, on hat_cervical.stl) [lifted 0.9 mm to 2 mm outside the surface]"}
  - {name: trapezius_descending_insertion_r, bone: clavicle_r, pos: [-0.030691, 0.02695, 0.097892], source: "WU TRP1 clavicle point (lateral third, posterior border) [lifted 2.1 mm to 2 mm outside the surface]"}
  - {name: trapezius_transverse_origin_r, bone: thorax, pos: [-0.084819, 0.008026, 0.003038], source: "mean of WU TRP2 and TRP3 thorax points (C7-T3 spinous processes)"}
  - {name: trapezius_transverse_insertion_r, bone: scapula_r, pos: [-0.046526, -0.00386, -0.028985], source: "mean of WU TRP2 (acromion) and TRP3 (spine) scapula points [lifted 2.9 mm to 2 mm outside the surface]"}
  - {name: trapezius_ascending_origin_r, bone: thorax, pos: [-0.115981, -0.105564, 0.000684], source: "WU TRP4 thorax point (T8-T10 spinous processes)"}
  - {name: trapezius_ascending_insertion_r, bone: scapula_r, pos: [-0.08054, -0.014877, -0.079126], source: "WU TRP4 scapula point (tubercle at the spine root) [lifted 2.4 mm to 2 mm outside the surface]"}
  - {name: platysma_origin_r, bone: thorax, pos: [0.039745, -0.06136, 0.065728], source: "digitised: thorax.stl, anterior surface of ribs 2-3 below the clavicle midpoint (fascia over pectoralis major; no public model) [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: platysma_insertion_r, bone: clavicle_r, pos: [0.003006, 0.007411, 0.043921], source: "digitised: clavicle.stl, anterosuperior surface of the medial third, where the sheet crosses the clavicle (no public model) [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: acromioclavicular_clavicle_r, bone: clavicle_r, pos: [-0.027288, 0.027005, 0.117301], source: "digitised: clavicle.stl, superior surface of the acromial end [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: acromioclavicular_scapula_r, bone: scapula_r, pos: [-0.015996, 0.004645, -0.00581], source: "digitised: scapula.stl, superior surface of the acromion at the medial (articular) margin [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: trapezoid_clavicle_r, bone: clavicle_r, pos: [-0.024122, 0.012216, 0.106056], source: "digitised: clavicle.stl, trapezoid line on the inferior surface of the lateral third [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: trapezoid_scapula_r, bone: scapula_r, pos: [-0.005638, -0.013746, -0.034173], source: "digitised: scapula.stl, superior surface of the coracoid process at its bend [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: coracohumeral_scapula_r, bone: scapula_r, pos: [-0.004517, -0.024968, -0.026534], source: "digitised: scapula.stl, lateral border of the coracoid base (MS coracohum-P2 (-0.006,-0.026,-0.025) lies 3 mm off it) [lifted 2.0 mm to 2 mm outside the surface]"}
  - {name: coracohumeral_side_r, bone: humerus_r, pos: [0.02345, 0.014197, -0.009072], source: "MS LIGhh_s_ellipsoid_coracohum_1_sidesite (0.01817, 0.01067, -0.006444), moved out along the ray from the humeral_head_r centre from 23.1 mm to 30 mm (outside the sphere: only its direction counts)"}
  - {name: coracohumeral_humerus_r, bone: humerus_r, pos: [0.021195, 0.012067, -0.003011], source: "MS coracohum-P1 (greater/lesser tubercle) [lifted 1.6 mm to 2 mm outside the surface]; 25.3 mm from the humeral_head_r centre, outside the sphere"}
  - {name: interclavicular_thorax_r, bone: thorax, pos: [0.007075, -0.003211, 0.003000], source: "digitised: thorax.stl, manubrium superior border at the jugular notch, 3 mm right of the midline [placed 2 mm outside the surface; source point 2.2 mm from it]"}
  - {name: interclavicular_clavicle_r, bone: clavicle_r, pos: [-0.001662, 0.011828, 0.003666], source: "digitised: clavicle.stl, superior border of the sternal end [placed 2 mm outside the surface; source point 1.0 mm from it]"}
  - {name: sternoclavicular_anterior_thorax_r, bone: thorax, pos: [0.013154, -0.006422, 0.003040], source: "digitised: thorax.stl, anterior surface of the manubrium at the jugular notch, 3 mm right of the midline [placed 2 mm outside the surface; source point 0.0 mm from it]"}
  - {name: sternoclavicular_anterior_superior_clavicle_r, bone: clavicle_r, pos: [0.009447, -0.008238, -0.001116], source: "digitised: clavicle.stl, anterior margin of the sternal articular surface [placed 2 mm outside the surface; source point 0.0 mm from it]"}
  - {name: sternoclavicular_anterior_inferior_clavicle_r, bone: clavicle_r, pos: [0.004211, -0.015431, 0.014732], source: "digitised: clavicle.stl, anteroinferior margin of the sternal end [placed 2 mm outside the surface; source point 0.0 mm from it]"}
  - {name: sternoclavicular_anterior_inferior_thorax_r, bone: thorax, pos: [0.013150, -0.021219, 0.035504], source: "digitised: thorax.stl, manubrium below the clavicular notch, at the first costal cartilage [placed 2 mm outside the surface; source point 0.0 mm from it]"}
  - {name: sternoclavicular_posterior_thorax_r, bone: thorax, pos: [0.001934, -0.003972, 0.003284], source: "digitised: thorax.stl, posterior surface of the manubrium at the jugular notch, 3 mm right of the midline [placed 2 mm outside the surface; source point 0.6 mm from it]"}
  - {name: sternoclavicular_posterior_superior_clavicle_r, bone: clavicle_r, pos: [-0.015973, -0.001209, 0.000156], source: "digitised: clavicle.stl, posterior margin of the sternal articular surface [placed 2 mm outside the surface; source point 0.0 mm from it]"}
  - {name: sternoclavicular_posterior_inferior_clavicle_r, bone: clavicle_r, pos: [-0.006782, -0.013301, 0.001182], source: "digitised: clavicle.stl, posteroinferior margin of the sternal end [placed 2 mm outside the surface; source point 0.0 mm from it]"}
  - {name: sternoclavicular_posterior_inferior_thorax_r, bone: thorax, pos: [0.005605, -0.007943, 0.033700], source: "digitised: thorax.stl, lateral lip of the clavicular notch [placed 2 mm outside the surface; source point 0.0 mm from it]"}
  - {name: glenohumeral_superior_scapula_r, bone: scapula_r, pos: [-0.016929, -0.024198, -0.017395], source: "MS s_glenohum-P2 [placed 2 mm outside the surface; source point 3.1 mm from it]"}
  - {name: glenohumeral_superior_side_r, bone: humerus_r, pos: [0.012720, 0.014705, -0.019854], source: "MS LIGhh_s_ellipsoid_s_glenohum_1_sidesite [moved out along the ray from the humeral_head_r centre to 30.0 mm, outside the sphere]"}
  - {name: glenohumeral_superior_humerus_r, bone: humerus_r, pos: [0.018246, 0.011171, -0.009160], source: "MS s_glenohum-P1 [moved out along the ray from the humeral_head_r centre to 24.6 mm, outside the sphere]"}
  - {name: glenohumeral_middle_scapula_r, bone: scapula_r, pos: [-0.014258, -0.030063, -0.019421], source: "MS m_glenohum-P2 [placed 2 mm outside the surface; source point 2.4 mm from it]"}
  - {name: glenohumeral_middle_side_r, bone: humerus_r, pos: [0.015796, 0.004956, -0.022601], source: "MS LIGhh_mi_ellipsoid_m_glenohum_1_sidesite [moved out along the ray from the humeral_head_r centre to 30.0 mm, outside the sphere]"}
  - {name: glenohumeral_middle_humerus_r, bone: humerus_r, pos: [0.018132, 0.003574, -0.013968], source: "MS m_glenohum-P1 [moved out along the ray from the humeral_head_r centre to 24.6 mm, outside the sphere]"}
  - {name: glenohumeral_inferior_scapula_r, bone: scapula_r, pos: [-0.012584, -0.030628, -0.021079], source: "the anterior band's glenoid origin: the glenoid rim at 3 o'clock (tools/place_capsule_sites.py; reference pose, 12 superior, 3 anterior), 14 deg from the glenoid axis, 2 mm off the bone toward the head. The anterior band arises from the anterior labrum at or just above the glenoid notch (Snyder, in Funk L, shoulderdoc.co.uk/article/484), the IGHL complex between 2 and 9 o'clock in every specimen, 3 to 8 in 87.6 % (Steinbeck et al. 1998, J Shoulder Elbow Surg 7:122; same article), its anterior band the complex's anterosuperior edge (Elsevier Complete Anatomy, 'Inferior glenohumeral ligament'; O'Brien et al. 1990, Am J Sports Med 18:449): 3 o'clock. MS i_glenohum-P2 (-0.0195, -0.0361, -0.0191) lies at 5.7 o'clock only 10 deg from the glenoid axis, on the glenoid face rather than its rim (the same tool)"}
  - {name: glenohumeral_inferior_side_r, bone: humerus_r, pos: [0.01586, -0.01676, -0.01806], source: "chosen: anteroinferior of the head, 30 mm from the humeral_head_r centre (the margin site's direction turned 14 deg anterior), selects the anteroinferior side of humeral_head_r, over which the band runs from the anterior glenoid rim to the inferior neck"}
  - {name: glenohumeral_inferior_margin_r, bone: humerus_r, pos: [0.00826, -0.01531, -0.01615], source: "where the anterior band leaves the head: the articular margin 35 deg below the humeral_head_r centre in the azimuth of MS i_glenohum-P1 (anteromedial), 24.6 mm from its centre, outside the sphere (the band's wrap ends here). MS i_glenohum-P1 (0.0099, -0.0032, -0.0202) lay 2 mm below the head centre, on the articular surface at the level of the MGHL's insertion; the IGHL complex inserts on the inferior anatomical neck, just below the articular margin, in a collar- or V-shaped attachment, its anterior band anteroinferiorly (O'Brien SJ et al. 1990, Am J Sports Med 18:449-456), which is why it is lax with the arm at the side and tightens in abduction. With the MS point the band was the first to tighten in external rotation at the side (53 deg, before the CHL, SGHL and MGHL at 85), which O'Brien 1990 and Turkel et al. 1981 (J Bone Joint Surg Am 63:1208) give to the IGHL only at 90 deg of abduction"}
  - {name: glenohumeral_inferior_humerus_r, bone: humerus_r, pos: [0.00639, -0.01417, -0.01223], source: "the inferior anatomical neck below glenohumeral_inferior_margin_r: nearest humerus.stl surface point to it, lifted 2 mm along the ray from the humeral_head_r centre (20.4 mm from it, inside the head sphere, hence the margin site before it)"}
  - {name: glenohumeral_posterior_scapula_r, bone: scapula_r, pos: [-0.033070, -0.034347, -0.011171], source: "digitised: scapula.stl, posteroinferior glenoid rim [placed 2 mm outside the surface; source point 5.0 mm from it]"}
  - {name: glenohumeral_posterior_side_r, bone: humerus_r, pos: [-0.020706, -0.021501, 0.008912], source: "chosen: posteroinferior of the head"}
  - {name: glenohumeral_posterior_humerus_r, bone: humerus_r, pos: [-0.019538, -0.008302, -0.012189], source: "digitised: humerus.stl, posteroinferior anatomical neck [placed 2 mm outside the surface; source point 0.0 mm from it]"}
  - {name: glenohumeral_posterosuperior_scapula_r, bone: scapula_r, pos: [-0.029993, -0.021846, -0.011845], source: "digitised: scapula.stl, posterosuperior glenoid rim, 12 mm above the posterior band's scapular end [placed 2 mm outside the surface; source point 1.8 mm from it]"}
  - {name: glenohumeral_posterosuperior_side_r, bone: humerus_r, pos: [-0.020706, 0.019101, 0.008912], source: "chosen: posterosuperior of the head (the posterior band's side site mirrored about the head centre's horizontal plane; 30 mm from the humeral_head_r centre, outside it)"}
  - {name: glenohumeral_posterosuperior_humerus_r, bone: humerus_r, pos: [-0.020199, 0.006131, -0.012583], source: "digitised: humerus.stl, posterosuperior anatomical neck (the posterior band's humeral end mirrored about the head centre's horizontal plane, then to the nearest surface point) [placed 2 mm outside the surface; source point 1.2 mm from it]; 26.5 mm from the humeral_head_r centre, outside the sphere"}
  - {name: elbow_tip_r, bone: humerus_r, pos: [0.0061, -0.2904, -0.0123], role: end_effector, source: "MS ulna_r body pos in humerus_r = MoBL elbow (humeroulnar) joint centre, between the epicondyles"}
  # Girdle ligaments beyond the paper's seven (issue 9): conoid and costoclavicular attachments, digitised on
  # the meshes at the reference pose and lifted 2 mm toward the ligament's other end (the ligaments bridge a gap).
  - {name: conoid_clavicle_r, bone: clavicle_r, pos: [-0.02792, 0.008529, 0.077777], source: "digitised: clavicle.stl, conoid tubercle: the posterior edge of the inferior surface 47 mm medial to the acromial end (Gray's Anatomy 1918, p. 316: the conoid's base on the coracoid tuberosity of the under surface; about 4.5 cm medial to the acromial end in cadaver series) [lifted 2 mm toward conoid_scapula_r]"}
  - {name: conoid_scapula_r, bone: scapula_r, pos: [-0.020583, -0.013455, -0.047692], source: "digitised: scapula.stl, posteromedial knuckle at the base of the coracoid process, 12 mm medial to the trapezoid's attachment (Gray's Anatomy 1918, p. 316: apex at a rough impression at the base of the coracoid, medial to the trapezoid ligament) [lifted 2 mm toward conoid_clavicle_r]"}
  - {name: costoclavicular_clavicle_r, bone: clavicle_r, pos: [-0.001513, -0.011935, 0.021059], source: "digitised: clavicle.stl, costal tuberosity: the posteroinferior margin of the sternal end (the section's vertex farthest down and back from its centre) 24 mm lateral of the SC centre (Gray's Anatomy 1918, sternoclavicular articulation: the rough impression on the under surface of the sternal end; Tubbs et al. 2009, Rom J Morphol Embryol 50:475: from the inferior surface of the medial clavicle just lateral to the joint) [lifted 2 mm toward costoclavicular_thorax_r]"}
  - {name: costoclavicular_thorax_r, bone: thorax, pos: [0.007311, -0.015305, 0.042233], source: "digitised: thorax.stl, upper surface of the first costal cartilage at its medial part: the nearest rib-surface point anterior, medial and below costoclavicular_clavicle_r, so that the band ascends backward and laterally (Gray's Anatomy 1918: attached below to the upper and medial part of the cartilage of the first rib, it ascends obliquely backward and lateralward; Tubbs et al. 2009: to the medial end of the first rib and first costal cartilage); 15.2 mm from the clavicle's surface point, inside the 1-2 cm Tubbs et al. measured (medial and lateral lengths); backward by 0.6 mm only, the rib surface in front of the tuberosity falling away on these meshes. Before, the rib end lay 6 mm behind the clavicle end and the band ascended forward [lifted 2 mm toward costoclavicular_clavicle_r]"}

wraps:
  - {name: humeral_head_r, bone: humerus_r, type: sphere, pos: [0.0004, -0.0012, 0.0024], radius: 0.0242, fit: head, source: "the paper's 'sphere of the same shape as the humeral head': least-squares sphere fitted to the humerus.stl head (the compiler's head fit: centre (0.0004, -0.0012, 0.0024), 2.7 mm from the GH centre, r 0.0242); Iannotti et al. 1992 (J Bone Joint Surg Am 74:491) measured a coronal head radius of curvature of 24 +/- 2.1 mm. MS head spheres bracket it: LIGhh_mi_ellipsoid_m_glenohum r 0.019, INFSP_and_TMIN_hum_head_ellipsoid_TMIN r 0.025 at (-0.0009, -0.0005, 0.0033). Every end site of a path on it lies outside it (MuJoCo skips a wrap whose end is inside)"}
  - {name: humeral_head_sagittal_r, bone: humerus_r, type: cylinder, pos: [0.0004, -0.0012, 0.0024], radius: 0.0242, half_length: 0.024, source: "the fitted head humeral_head_r (same centre and radius) as a cylinder along the humerus frame's mediolateral z axis: its sagittal great circle, round which the posterior acromial fibres and the posterior (spinal) deltoid slide in flexion and extension. Used because on the sphere the posterior strand's origin, insertion and the sphere centre fall in one line near 30-35 deg of flexion, where MuJoCo's sphere wrap plane is undefined and the path flips side for one step (measured: -23 to -4 mm and back within 10 deg); the cylinder fixes the wrap plane to the sagittal plane. Half-length: the head's half-width (about 24 mm, the fitted radius)"}
  - {name: humeral_head_anterolateral_r, bone: humerus_r, type: cylinder, pos: [0.0004, -0.0012, 0.0024], euler_deg: [0.0, 135.0, 0.0], radius: 0.0242, half_length: 0.024, source: "the fitted head humeral_head_r (same centre and radius) as a cylinder whose axis is the head's anteromedial-posterolateral diameter (the humerus frame's z axis turned 135 deg about its long y axis), so that its wrap plane contains the long axis and the anterolateral direction (deltoid_acromial_side1_r, over the greater tuberosity): the section of the head over which the anterior fibres of the acromial part slide, lateral of the head with the arm at the side, in front of it in flexion. Used because with the arm at the side the anterior strand's origin-insertion line passes 2.6 mm from the sphere centre, so the sphere wrap's plane (through both ends and the centre) is nearly undefined and turned 45 deg within 5 deg of flexion, flipping the path from the back of the head to its front (measured: -15.7 mm at 5 deg, +21.0 at 10 deg); the cylinder fixes the plane. The cylinder contains the sphere, so the path never enters the head. Half-length: as humeral_head_sagittal_r"}
  - {name: humerus_cyl_r, bone: humerus_r, type: cylinder, pos: [0.0017, -0.0958, 0.0011], euler_deg: [88.866, -1.144, 3.418], radius: 0.0109, fit: shaft, half_length: 0.12, source: "MS delt2hum_cylinder (humeral shaft; used by MS DELT2 and LAT1-3)"}
  - {name: supraspinatus_sphere_r, bone: humerus_r, type: sphere, pos: [0.00110546, 0.00820496, 0.00197985], radius: 0.0202151, source: "MS SUPSP_ellipsoid_SUPSP (sphere)"}
  - {name: teres_lat_cyl_r, bone: humerus_r, type: cylinder, pos: [0.0007, -0.0443, -0.0055], euler_deg: [88.006, -3.65, 81.016], radius: 0.007, half_length: 0.02, source: "MS TMAJ_LAThum_cylinder"}
  - {name: teres_major_sphere_r, bone: humerus_r, type: sphere, pos: [-0.0016, 0.0092, 0.0052], radius: 0.03, source: "MS LAT_TMAJ2hh_sphere"}
  - {name: pectoralis_cyl_r, bone: humerus_r, type: cylinder, pos: [0.002, -0.0508, -0.0017], euler_deg: [89.324, -4.44, -53.05], radius: 0.009, half_length: 0.035, source: "MS PEC12hum_cylinder"}
  - {name: pectoralis_head_sphere_r, bone: humerus_r, type: sphere, pos: [0.0007, 0.035, 0.006], radius: 0.03, source: "MS TMAJ_LAT_PEC_CORBhh_sphere"}
  - {name: pectoralis_clavicular_sphere_r, bone: humerus_r, type: sphere, pos: [0.0013, -0.0038025, -0.00251178], radius: 0.0221545, source: "MS PEC1hh_ellipsoid_PECM1 (sphere)"}
  - {name: thorax_sphere_r, bone: thorax, type: sphere, pos: [-0.0386, -0.1273, 0.0709], radius: 0.08, source: "MS chest_r Thorax_ellipsoid (a sphere r 0.08 in MS; WU thorax wrap centre is the same point)"}
  - {name: thorax_cylinder_superior_r, bone: thorax, type: cylinder, pos: [-0.022, -0.1467, 0.07], euler_deg: [-100.2142, -12.1509, -2.2504], radius: 0.0319, half_length: 0.17, source: "SETH Thorax wrap ellipsoid (centre (-0.022, -0.1467, 0.07), semi-axes 0.0741, 0.1700, 0.0705 m, xyz_body_rotation (-0.17, -0.0384, 0.2122) rad), over which Seth wraps every serratus part, as a cylinder along its long axis (euler = that rotation, then -90 deg about x so that the local z is the ellipsoid's y) for the superior strand: radius = the mean short semi-axis 0.0723 m x sqrt(1 - (h/0.17)^2), the ellipsoid's cross-section where the strand runs, h = 0.1525 m the mean height along the axis of Seth's SerratusAnterior_S ends at the reference; MuJoCo wraps no ellipsoids, and the strands run round the chest wall, across the long axis"}
  - {name: thorax_cylinder_middle_r, bone: thorax, type: cylinder, pos: [-0.022, -0.1467, 0.07], euler_deg: [-100.2142, -12.1509, -2.2504], radius: 0.0639, half_length: 0.17, source: "SETH Thorax wrap ellipsoid (centre (-0.022, -0.1467, 0.07), semi-axes 0.0741, 0.1700, 0.0705 m, xyz_body_rotation (-0.17, -0.0384, 0.2122) rad), over which Seth wraps every serratus part, as a cylinder along its long axis (euler = that rotation, then -90 deg about x so that the local z is the ellipsoid's y) for the middle strand: radius = the mean short semi-axis 0.0723 m x sqrt(1 - (h/0.17)^2), the ellipsoid's cross-section where the strand runs, h = 0.0793 m the mean height along the axis of Seth's SerratusAnterior_M ends at the reference; MuJoCo wraps no ellipsoids, and the strands run round the chest wall, across the long axis"}
  - {name: thorax_cylinder_inferior_r, bone: thorax, type: cylinder, pos: [-0.022, -0.1467, 0.07], euler_deg: [-100.2142, -12.1509, -2.2504], radius: 0.0718, half_length: 0.17, source: "SETH Thorax wrap ellipsoid (centre (-0.022, -0.1467, 0.07), semi-axes 0.0741, 0.1700, 0.0705 m, xyz_body_rotation (-0.17, -0.0384, 0.2122) rad), over which Seth wraps every serratus part, as a cylinder along its long axis (euler = that rotation, then -90 deg about x so that the local z is the ellipsoid's y) for the inferior strand: radius = the mean short semi-axis 0.0723 m x sqrt(1 - (h/0.17)^2), the ellipsoid's cross-section where the strand runs, h = 0.0189 m the mean height along the axis of Seth's SerratusAnterior_I ends at the reference; MuJoCo wraps no ellipsoids, and the strands run round the chest wall, across the long axis"}

# Ligaments: the paper's 7 per side and, after them, the conoid and costoclavicular. A broad ligament is
# several bands (`band_of`), each a tendon, because one straight band can only resist the motions that
# lengthen it: a ball joint needs bands on opposite sides to be bounded in both directions of each axis.
# - Ligamenta glenohumeralia: the paper's one name for the capsule; here its three classic bands
#   from MS (superior, middle, inferior = anterior part of the IGHL complex, all anterior) plus the
#   posterior part of the inferior band (digitised: posteroinferior glenoid rim to posteroinferior
#   anatomical neck), without which nothing resists flexion and internal rotation, and a posterosuperior
#   band (posterosuperior glenoid rim to posterosuperior neck): the posterior capsule's tension lies
#   superiorly with the arm adducted and internally rotated and shifts inferiorly with elevation. All wrap on
#   humeral_head_r ("a sphere of the same shape as the humeral head").
#   The anterior IGHL band's glenoid end is placed on the rim at its published clock position by
#   tools/place_capsule_sites.py, which also prints the hour of every band's scapular end (the posterior
#   band's digitised end is at 8.6 o'clock, inside the 7-9 o'clock O'Brien et al. 1990 give it).
# - Sternoclavicular anterior / posterior: two bands each (superior fibres along the joint margin to
#   the manubrium at the jugular notch, inferior fibres down to the manubrium at the first costal
#   cartilage). About MoBL's SC centre (the medial tip of the clavicle) the interclavicular band alone
#   cannot stop depression: its clavicle end is 14 mm from the centre and its length peaks at 3 mm of
#   stretch; the posterior inferior band does.
# - The paper's table lists the coracohumeral ligament as clavicle -> scapula; anatomically it runs from
#   the coracoid base to the humeral tubercles, which is what is modelled.
# Stiffness: trapezoid from Harris et al. 2000 (Am J Sports Med 28:103): intact coracoclavicular
# complex 103 +/- 30 N/mm, no difference between conoid and trapezoid -> half. The others
# k = E*A/L0 with E ~ 50 MPa (secant modulus of shoulder capsule: Bigliani et al. 1992, J Orthop Res
# 10:187, IGHL 5.5 MPa at ~11 % strain), L0 about the reference length and A an estimated
# cross-section, ranked as measured: posterior SC capsule >= anterior (Spencer et al. 2002, JSES 11:43;
# Dennis et al. 2000), interclavicular of little effect (Spencer 2002); coracohumeral more robust
# than the GH bands (Burkart & Debski 2002, CORR 400:32).
# Slack: AC, interclavicular and the superior SC bands 2 % of joint play; the trapezoid the length
# Debski et al. 1997 measured. The GH bands, the inferior SC bands, the costoclavicular and the conoid
# are slack over most of the range (the hanging arm's capsule is lax) and calibrated by one rule
# (tools/calibrate_ligament_slack.py): taut 5 deg before the end of the published passive range of the
# motion each band is the primary restraint of (a single published value where there is one, else the
# range's lower end), measured with the scapula held as the probe holds it:
# - CHL, SGHL, MGHL: external rotation at the side, 90 deg (Orthopaedic Clinic Singapore, 'Passive
#   external rotation': range 90, limited by the anterior capsule; CHL/SGHL: Harryman et al. 1992, JBJS
#   74:53; CHL: Izumi et al. 2011, BMC Sports Sci Med Rehabil 3:2, strained most in external rotation at
#   0 deg of elevation);
# - IGHL anterior band: abduction, 90 deg (passive GH abduction with the scapula held 80-100, Ombregt;
#   90, Orthopaedic Clinic Singapore);
# - posterosuperior band: internal rotation at the side, 70 deg (70-90 with the arm at the side and the
#   elbow flexed, 180-degree-system goniometry table);
# - posteroinferior band: flexion, 90 deg (glenohumeral flexion with the scapula fixed: 90, the same
#   table; 80-90 with scapula and clavicle fixed, Physiotutors 'Shoulder passive range of motion'); the
#   GH share of active elevation, 100-120 deg (Inman 1944, Braman 2009), is reached with the humerus
#   externally rotated and is not this probe's protocol;
# - SC inferior anterior band and costoclavicular: elevation, 30 deg; SC inferior posterior band:
#   depression, 10 deg;
# - conoid: AC upward rotation, 14.6 deg, the upward rotation of the scapula on the clavicle from rest to
#   90 deg of scapular-plane abduction, in vivo and in passively moved cadavers (Teece et al. 2008, J Orthop
#   Sports Phys Ther 38:181): no end of the passive AC range is published, and the passive range must admit
#   at least the motion the joint makes; as the scapula rotates upward the coracoclavicular ligament
#   tightens and turns the clavicle about its axis (Inman et al. 1944), and it is slack over the first
#   20-25 deg of arm elevation (Funk & Sulzmann 2019, shoulderdoc.co.uk/article/1714).
# Every range compared, with its source: shoulder_runtime.anatomy.references.ROM_REFERENCES. Rerun the
# tool after moving any of these bands' points.
ligaments:
  - name: interclavicular_r
    path: [interclavicular_thorax_r, interclavicular_clavicle_r]
    stiffness_n_per_m: 20000.0
    slack_factor: 1.02
    source: "Lig. interclaviculare (the paper's manubrium -> clavicle), one band per side from the jugular notch to the superior border of the sternal end; k = E*A/L0 = 50 MPa x 10 mm2 / 25 mm; 2 % joint play"
  - name: sternoclavicular_anterior_superior_r
    band_of: sternoclavicular_anterior_r
    path: [sternoclavicular_anterior_thorax_r, sternoclavicular_anterior_superior_clavicle_r]
    stiffness_n_per_m: 50000.0
    slack_factor: 1.02
    source: "Lig. sternoclaviculare anterius, band along the anterior margin of the joint to the front of the manubrium at the jugular notch (restrains retraction and posterior rotation); k = E*A/L0 = 50 MPa x 20 mm2 / 20 mm; 2 % joint play"
  - name: sternoclavicular_anterior_inferior_r
    band_of: sternoclavicular_anterior_r
    path: [sternoclavicular_anterior_inferior_thorax_r, sternoclavicular_anterior_inferior_clavicle_r]
    stiffness_n_per_m: 50000.0
    slack_length_m: 0.02265
    source: "Lig. sternoclaviculare anterius, inferior band from the anteroinferior margin of the sternal end down to the manubrium at the first costal cartilage (with no separate costoclavicular ligament in the paper's set, it is the elevation restraint); k = E*A/L0 = 50 MPa x 20 mm2 / 20 mm; slack: taut at elevation 25 deg (tools/calibrate_ligament_slack.py)"
  - name: sternoclavicular_posterior_superior_r
    band_of: sternoclavicular_posterior_r
    path: [sternoclavicular_posterior_thorax_r, sternoclavicular_posterior_superior_clavicle_r]
    stiffness_n_per_m: 50000.0
    slack_factor: 1.02
    source: "Lig. sternoclaviculare posterius, band along the posterior margin of the joint to the back of the manubrium at the jugular notch (restrains protraction and anterior rotation); k = E*A/L0 = 50 MPa x 20 mm2 / 20 mm; 2 % joint play"
  - name: sternoclavicular_posterior_inferior_r
    band_of: sternoclavicular_posterior_r
    path: [sternoclavicular_posterior_inferior_thorax_r, sternoclavicular_posterior_inferior_clavicle_r]
    stiffness_n_per_m: 50000.0
    slack_length_m: 0.00929
    source: "Lig. sternoclaviculare posterius, inferior band from the posteroinferior margin of the sternal end to the lateral lip of the clavicular notch (the depression restraint about this joint centre, with the interclavicular band); k = E*A/L0 = 50 MPa x 10 mm2 / 10 mm; slack: taut at depression 5 deg (tools/calibrate_ligament_slack.py)"
  - name: acromioclavicular_r
    path: [acromioclavicular_clavicle_r, acromioclavicular_scapula_r]
    stiffness_n_per_m: 50000.0
    slack_factor: 1.02
    source: "Lig. acromioclaviculare (superior part); k = E*A/L0 = 50 MPa x 13 mm2 / 13 mm"
  - name: trapezoid_r
    path: [trapezoid_clavicle_r, trapezoid_scapula_r]
    stiffness_n_per_m: 52000.0
    slack_length_m: 0.0115
    source: "Lig. trapezoideum; k = half of the intact coracoclavicular complex, 103 N/mm (Harris et al. 2000); slack length 11.5 mm = trapezoid length measured by Debski et al. 1997 (Am J Sports Med 25:858), 1.07 x the 10.8 mm between its attachments' nearest bone-surface points here (its sites, 2 mm off the bones, are 8.6 mm apart, so it tightens with the bones 13.6 mm apart)"
  - name: coracohumeral_r
    path: [coracohumeral_scapula_r, {wrap: humeral_head_r, sidesite: coracohumeral_side_r}, coracohumeral_humerus_r]
    stiffness_n_per_m: 40000.0
    slack_length_m: 0.06085
    source: "Lig. coracohumerale; k = E*A/L0 = 50 MPa x 30 mm2 / 37 mm (more robust than the GH bands, Burkart & Debski 2002); slack: taut at external rotation 85 deg (tools/calibrate_ligament_slack.py)"
  - name: glenohumeral_superior_r
    band_of: glenohumeral_r
    path: [glenohumeral_superior_scapula_r, {wrap: humeral_head_r, sidesite: glenohumeral_superior_side_r}, glenohumeral_superior_humerus_r]
    stiffness_n_per_m: 40000.0
    slack_length_m: 0.05364
    source: "Ligamenta glenohumeralia, superior band (MS s_glenohum_ligament); k = E*A/L0 = 50 MPa x 25 mm2 / 30 mm; slack: taut at external rotation 85 deg (tools/calibrate_ligament_slack.py)"
  - name: glenohumeral_middle_r
    band_of: glenohumeral_r
    path: [glenohumeral_middle_scapula_r, {wrap: humeral_head_r, sidesite: glenohumeral_middle_side_r}, glenohumeral_middle_humerus_r]
    stiffness_n_per_m: 40000.0
    slack_length_m: 0.05807
    source: "Ligamenta glenohumeralia, middle band (MS m_glenohum_ligament); k = E*A/L0 = 50 MPa x 25 mm2 / 30 mm; slack: taut at external rotation 85 deg (tools/calibrate_ligament_slack.py)"
  - name: glenohumeral_inferior_r
    band_of: glenohumeral_r
    path: [glenohumeral_inferior_scapula_r, {wrap: humeral_head_r, sidesite: glenohumeral_inferior_side_r}, glenohumeral_inferior_margin_r, glenohumeral_inferior_humerus_r]
    stiffness_n_per_m: 40000.0
    slack_length_m: 0.06054
    source: "Ligamenta glenohumeralia, inferior band, anterior part (MS i_glenohum_ligament, its glenoid end moved to the 3 o'clock rim (see glenohumeral_inferior_scapula_r) and its humeral end to the inferior anatomical neck (see glenohumeral_inferior_margin_r)); the primary restraint of abduction, which it limits in the hyperabduction test (Gagey OJ, Gagey N 2001, J Bone Joint Surg Br 83:69-74); k = E*A/L0 = 50 MPa x 25 mm2 / 30 mm; slack: taut at abduction 85 deg (tools/calibrate_ligament_slack.py)"
  - name: glenohumeral_posterosuperior_r
    band_of: glenohumeral_r
    path: [glenohumeral_posterosuperior_scapula_r, {wrap: humeral_head_r, sidesite: glenohumeral_posterosuperior_side_r}, glenohumeral_posterosuperior_humerus_r]
    stiffness_n_per_m: 40000.0
    slack_length_m: 0.03437
    source: "Ligamenta glenohumeralia, posterosuperior capsule (digitised; MS has no posterior band): with the arm adducted and internally rotated the tension develops in the posterosuperior capsule, and shifts posteroinferior with abduction (Orthopaedic Clinic Singapore, 'Anatomy and biomechanics of the glenohumeral capsule', https://www.orthopaedicclinic.com.sg/shoulder/anatomy-and-biomechanics-of-the-glenohumeral-capsule/); k = E*A/L0 = 50 MPa x 25 mm2 / 30 mm as the other GH bands; slack: taut at internal rotation 65 deg (tools/calibrate_ligament_slack.py)"
  - name: glenohumeral_posterior_r
    band_of: glenohumeral_r
    path: [glenohumeral_posterior_scapula_r, {wrap: humeral_head_r, sidesite: glenohumeral_posterior_side_r}, glenohumeral_posterior_humerus_r]
    stiffness_n_per_m: 40000.0
    slack_length_m: 0.03708
    source: "Ligamenta glenohumeralia, inferior band, posterior part (digitised; MS has no posterior band): the posteroinferior capsule, which limits posterior translation with the arm forward flexed (Orthopaedic Clinic Singapore, 'Posterior capsule', https://www.orthopaedicclinic.com.sg/shoulder/posterior-capsule/) and whose tightening blocks flexion with an obligate anterosuperior translation (Harryman et al. 1990, J Bone Joint Surg Am 72:1334); internal rotation with the arm at the side is the posterosuperior band's (above); k = E*A/L0 = 50 MPa x 25 mm2 / 30 mm; slack: taut at flexion 85 deg (tools/calibrate_ligament_slack.py), 5 deg before the end of glenohumeral flexion with the scapula fixed, 90 deg (see the comment above ligaments:)"
  # Conoid and costoclavicular (issue 9): not in the paper's seven; without them nothing but the SC capsule
  # bands holds the clavicle's elevation and the scapula's rotation on the clavicle.
  - name: conoid_r
    path: [conoid_clavicle_r, conoid_scapula_r]
    stiffness_n_per_m: 52000.0
    slack_length_m: 0.01761
    source: "Lig. conoideum (the medial part of the coracoclavicular ligament; Gray's Anatomy 1918, p. 316: the conoid limits the scapula's backward rotation on the clavicle, the trapezoid its forward rotation); k = half of the intact coracoclavicular complex, 103 N/mm, as the trapezoid (Harris et al. 2000: no difference between conoid and trapezoid); slack: taut at AC upward rotation 9.6 deg (tools/calibrate_ligament_slack.py), 5 deg before the 14.6 deg the AC joint rotates upward in vivo by 90 deg of abduction (Teece et al. 2008; see the comment above ligaments:); with 2 % joint play it was taut at 1 deg and stopped AC upward rotation at 3.7 deg"
  - name: costoclavicular_r
    path: [costoclavicular_thorax_r, costoclavicular_clavicle_r]
    stiffness_n_per_m: 136000.0
    slack_length_m: 0.02162
    source: "Lig. costoclaviculare (rhomboid ligament), first costal cartilage -> costal tuberosity of the clavicle; Gray's Anatomy 1918, p. 315: 'elevation of the shoulder is limited principally by the costoclavicular ligament'; k = E*A/L0 = 50 MPa x 40.8 mm2 / 15 mm with the dimensions Tubbs et al. 2009 (Rom J Morphol Embryol 50:475, 17 sides) measured: width 12 mm x thickness 3.4 mm, L0 the mean of its medial and lateral lengths, 1 and 2 cm (before: an estimated 30 mm2 / 10 mm, 150 kN/m); slack: taut at elevation 25 deg, 5 deg before the end of SC elevation 30 deg (tools/calibrate_ligament_slack.py)"

# paper_fmax_n: the paper's EMF table (for the report only; its pectoralis major row is the sternocostal part;
# a muscle of several strands has its row split by the strands' volume shares, as in shoulder-paper-forces.yaml).
muscles:
  - name: deltoid_clavicular_r
    path: [deltoid_clavicular_origin_r, {wrap: humeral_head_r, sidesite: deltoid_clavicular_side1_r}, deltoid_clavicular_via1_r, deltoid_clavicular_insertion_r]
    volume: {volume_cm3: 76.296, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): deltoideus_anterior_part (wrapping variant) 76.296 ml; l_opt 0.14025 m"}
    pennation_deg: 0.0
    paper_fmax_n: 118.0
    source: "MS DELT1 (MoBL) insertion and via DELT1-P2; origin at the centre of its clavicular attachment (see the site); MS via DELT1-P3 (scapula-fixed, 43 mm anterior of the scapula) replaced by the wrap on the fitted head humeral_head_r. Ackland abduction: at 10-50 deg the single line runs anteromedial of the head, over the coracoid (-27 mm at 10 deg, Ackland +4), where the real anterior deltoid is held in front of the head by the continuous deltoid sheet; one string is held there only by a fixed via, and both were measured worse over 10-120 deg (RMS abduction/flexion vs Ackland: MoBL scapula-fixed DELT1-P3 20.8/36.5 mm, the same point on the humerus 22.7/35.3 mm, this path 21.6/12.3 mm); the rise at 50-70 deg (7.3 mm per 5 deg) is the head wrap engaging smoothly, not a side switch. The cause is geometric: at 10 deg the origin (7 mm anterior of the GH centre at the reference) and DELT1-P2 lie nearly in one frontal plane with the head centre, so a sphere wrap's plane (through both ends and the centre) is frontal and the path passes medial or lateral of the head, never across its front. Measured and not taken (RMS abduction/flexion vs Ackland, 10-120 deg): two strands from the centres of the medial and lateral halves of the clavicular attachment 21.9/13.0 mm (both strands run medial at 10-30 deg: -34 and -21 mm); the head's sagittal section (humeral_head_sagittal_r, anterior side) instead of the sphere 19.2/12.0 mm with a 15 mm step; a humerus-fixed via in front of the head (29-40 mm from its centre, up to 40 deg lateral and 20 deg below the equator, with or without the sagittal wrap before it) 5.4-28.2/29.3-35.9 mm, or 20-50 mm below the head centre after the head sphere 5.9-19.3/16.1-26.8 mm (27 paths; over a further grid of 162 such paths, vias 30-60 mm below, spheres of 24-32 mm, the best worse-axis RMS is 16.2 mm): abduction can pass, never with flexion, but a point fixed in front of the head rotates behind the centre past 90 deg of flexion (-3 to -12 mm at 120 deg, Ackland +40); a head sphere enlarged to 30-35 mm 16-26/12-25 mm with side switches. What holds the real anterior deltoid in front of the head is the continuous deltoid sheet sliding over it, which needs a via that slides with the humerus (not in MuJoCo). Ackland flexion: the same cause, 4-20 mm too small; no public path does better, measured on our bones by tools/clavicular_flexor_peers.py (GH-only flexion, girdle at the reference; mm at 10/30/60/90/120 deg, RMS vs Ackland): Seth 2019 DeltoideusClavicle_A (opensim-core ThoracoscapularShoulderModel.osim, commit 2d55a535), held on the acromion by its scapula-fixed DeltoideusClavicle2-P2 (its deltsca ellipsoid never acts), 28/35/40/34/11, 15.0; Wu 2016 DELT1 (biobuddy Wu_Shoulder_Model_via_points.osim, commit 3f598b39; via on the clavicle's lateral end) 31.0; MoBL 4.1 DELT1 (biobuddy MOBL_ARMS_41.osim, its head wraps not evaluated) 48.6; DAS4 delt_clav_1-4 insertions on our origin (AbdnBiomechEng/arm-model das4_v4.osim, commit 9fa46153; its 27.2 mm head sphere never acts) 13.1-14.5; this path 12.3. MoBL abduction, MoBL flexion: not followed: with the scapula held, MoBL's scapula-fixed DELT1-P3 turns DELT1 into an extensor past 85 deg of flexion (-48 mm at 120 deg, Ackland +40), an artefact"
  - name: deltoid_acromial_anterior_r
    strand_of: deltoid_acromial_r
    path: [deltoid_acromial_origin_r, {wrap: humeral_head_anterolateral_r, sidesite: deltoid_acromial_side1_r}, deltoid_acromial_insertion_r]
    volume: {volume_cm3: 54.12, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): deltoideus_lateral_part (wrapping variant) 108.24 ml x 1/2, the anterior of two equal halves of the acromial attachment (see deltoid_acromial_posterior_origin_r); l_opt 0.132 m"}
    pennation_deg: 0.0
    paper_fmax_n: 16.2
    source: "The acromial part's anterior fibres: MS DELT2 (MoBL) ends (DELT2-P4 lies 2 mm from the centre of the anterior half of the attachment on the acromion's lateral border); MS vias DELT2-P2/P3 (22/17 mm off bone) replaced by a wrap on the head's anterolateral section humeral_head_anterolateral_r (the fitted head's radius, wrap plane through the greater tuberosity, on which these fibres lie; its MS shaft cylinder never engages: DELT2-P1 lies inside its radius). On the head sphere humeral_head_r this strand's wrap plane was nearly undefined with the arm at the side (the origin-insertion line passes 2.6 mm from the centre) and the path flipped from the back of the head to its front between 5 and 10 deg of flexion (-15.7 to +21.0 mm; +30.7 mm in the 2:1 rhythm); on the section it is 17.5 mm at rest and rises smoothly. Residual: the section is an infinite cylinder in MuJoCo, so where the origin's projection along its axis comes within its radius the wrap switches off (GH-only flexion 65-75 deg: 1.3 mm; 2:1 rhythm flexion 95-100 deg humerothoracic: +8.4 mm, measured). The acromial part is a multipennate sheet along the whole lateral border, whose anterior fibres cross the front of the head and posterior fibres its back (Gray's Anatomy, 41st ed., ch. 46); one line from DELT2-P4 (the earlier single path, this strand) flexed 21-34 mm (Ackland 0-12, 21.1 mm RMS), so the part is two strands with half the volume each, and Ackland and MoBL compare with their mean (measured, mean of the two strands, 10-120 deg: abduction 2.6 mm RMS vs Ackland, flexion 4.6). MoBL flexion: not followed: MoBL's one DELT2 line, held anterolateral of the head by its scapula-fixed DELT2-P3 (17 mm off the acromion), flexes 11-24 mm at 10-120 deg, about twice Ackland's 0-12 mm for the middle deltoid; the two strands' mean is -2 to 6 mm (17.3 mm RMS from MoBL, opposite sign at 10-25 deg, where Ackland is 0-3)"
  - name: deltoid_acromial_posterior_r
    strand_of: deltoid_acromial_r
    path: [deltoid_acromial_posterior_origin_r, {wrap: humeral_head_sagittal_r, sidesite: deltoid_acromial_posterior_side1_r}, deltoid_acromial_insertion_r]
    volume: {volume_cm3: 54.12, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): deltoideus_lateral_part (wrapping variant) 108.24 ml x 1/2, the posterior of two equal halves of the acromial attachment; l_opt 0.132 m"}
    pennation_deg: 0.0
    paper_fmax_n: 16.2
    source: "The acromial part's posterior fibres: from the centre of the posterior half of the attachment (the site) round the back of the head (humeral_head_sagittal_r) to MS DELT2-P1 (the deltoid tuberosity, shared with the anterior strand)"
  - name: deltoid_spinal_r
    path: [deltoid_spinal_origin_r, {wrap: humeral_head_sagittal_r, sidesite: deltoid_acromial_posterior_side1_r}, deltoid_spinal_via1_r, deltoid_spinal_insertion_r]
    volume: {volume_cm3: 41.58, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): deltoideus_posterior_part (wrapping variant) 41.58 ml; l_opt 0.1155 m"}
    pennation_deg: 0.0
    paper_fmax_n: 32.6
    source: "MS DELT3 (MoBL) ends; MS bulk via DELT3-P2 (scapula-fixed, 37 mm behind the scapula) replaced by a via on the back of the humeral head where the straight fibre line passes it (deltoid_spinal_via1_r), and the segment from the spine to it wraps the head's sagittal section (humeral_head_sagittal_r, on the back: the side site of the posterior acromial strand), so that the belly stays behind the head as the arm flexes (with the via alone the part turned flexor past 100 deg of flexion: +4 mm at 120 deg, Ackland -16.5, flexion 15.4 mm RMS). Measured 10-120 deg vs Ackland: abduction 3.8 mm RMS (-12.7 mm at 10 deg, Ackland -14; the earlier via on the abduction axis gave +1.5, the wrong sign), flexion 7.3 mm RMS. MoBL flexion: not followed: with the scapula held, MoBL's scapula-fixed DELT3-P2 turns DELT3 into a flexor past 85 deg of flexion (+19 mm at 120 deg, Ackland -16.5), the artefact this path avoids (-22.5 mm)"
  - name: supraspinatus_r
    path: [supraspinatus_origin_r, {wrap: supraspinatus_sphere_r, sidesite: supraspinatus_side1_r}, supraspinatus_insertion_r]
    volume: {volume_cm3: 21.996, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): supraspinatus 21.996 ml; l_opt 0.047 m"}
    pennation_deg: 0.0
    paper_fmax_n: 146.0
    source: "MS SUPSP path (MoBL) without its scapula-fixed via SUPSP-P2 (40 mm above the GH centre, under the acromion): the coracoacromial arch pushes the tendon down onto the head rather than pulling it through a point, and with the via the path turned adductor past 65 deg of abduction (-28 mm at 120 deg; Ackland +5.5 to +10.5) once the insertion rotated past it; without it the line runs fossa -> head wrap -> superior facet under the acromion (no bone crossing over 3 mm in the check poses) and abducts throughout. MoBL abduction: not followed, for that reason. Ackland flexion: 4 mm at 10 deg vs Ackland 37-39 mm (MoBL 0): with MoBL's origin and insertion the line crosses the top of the head nearly through the flexion axis; Ackland's sub-regions both flex strongly, which would need fibre paths we have no source for. MoBL flexion: the sign differs where MoBL exceeds 5 mm (60-120 deg: MoBL -8, this path +1.5 to -3), on Ackland's (positive) side"
  - name: infraspinatus_r
    path: [infraspinatus_origin_r, infraspinatus_via1_r, {wrap: humeral_head_r, sidesite: infraspinatus_side1_r}, infraspinatus_insertion_r]
    volume: {volume_cm3: 53.118, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): infraspinatus 53.118 ml; l_opt 0.065 m"}
    pennation_deg: 0.0
    paper_fmax_n: 140.0
    source: "MS INFSP path (MoBL) sites; wraps on the head sphere humeral_head_r, like the MoBL head wrap INFSP_and_TMIN_hum_head (kept in MS humerus_r as INFSP_and_TMIN_hum_head_ellipsoid, r 0.02), instead of MS infsp_new_cylinder, with which the path cut the humeral head 4.5-5.5 mm deep in 45 deg internal rotation and 150 deg flexion; reference length 0.3 mm longer"
  - name: subscapularis_superior_r
    strand_of: subscapularis_r
    path: [subscapularis_superior_origin_r, {wrap: humeral_head_r, sidesite: subscapularis_head_side_r}, subscapularis_superior_insertion_r]
    volume: {volume_cm3: 30.57, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): subscapularis 120 ml x the SETH Fmax*l_opt share of Subscapularis_S, 36.53/143.41 (S 540.4 N x 0.0676 m, M 609.0 N x 0.0744 m, I 854.0 N x 0.0721 m); l_opt 0.08 m"}
    pennation_deg: 4.0
    paper_fmax_n: 106.220
    source: "SETH Subscapularis_S: its origin and insertion, wrapped on the anterior side of the fitted humeral head humeral_head_r (Seth's hhead, radius 24.5 mm against 24.2; subscapularis_head_side_r) without Seth's scapula-fixed cylinder (MuJoCo takes one wrap between two sites). Measured over GH flexion and abduction 0-150 deg x axial rotation -60..+60 deg (110 poses, scapula at the reference), the strands' paths run at most 8.1 mm inside the scapula mesh (the glenoid neck, which Seth's cylinder keeps them off; 21-31 poses over 3 mm) and at most 2.8 mm inside the humerus; the MS single path ran 6.1 mm inside the humerus (21 poses over 3 mm); straight, or on the MS SUBSCAP sphere, they ran 10-15 mm inside the humerus, and on Seth's cylinder alone 13 mm. The subscapularis has superior, middle and inferior parts whose moment arms differ in sign (Ackland et al. 2008: at 10 deg of abduction the superior part abducts +5.0 mm and the inferior adducts -2.5; at 10 deg of flexion the superior flexes +28.5 mm, the inferior +9.5), which one line cannot take, so it is three strands as Seth 2019 models it, the volume, and the paper's 417 N (paper_fmax_n), shared by Seth's Fmax*l_opt shares as for the serratus, rhomboids and trapezius; the MS SUBSC single path (origin SUBSC-P3 with the scapula-fixed via SUBSC-P2) had 8.3 mm RMS against Ackland's abduction mean and 14.5 in flexion. Ackland abduction: the strands' mean follows Ackland's (3.0 mm RMS), but their order at 10 deg is the reverse of the sub-regions' (superior -2.3, middle +1.9, inferior +4.5 mm against +5.0, +0.5, -2.5). MoBL abduction: MoBL's single SUBSC abducts up to about 60 deg (+11.7 mm at 20 deg), where Ackland's mean and the strands adduct from about 20 deg. Ackland flexion: the strands follow MoBL (1.8 mm RMS), rising from -1.3 mm at 10 deg to +10.1 at 120 (every strand rises: superior +2.3 to +11.2, inferior -6.0 to +8.7), against Ackland's mean +19.7 falling to -3.0; straight or on the MS SUBSCAP sphere they gave 13.0 mm RMS and on Seth's scapula-fixed cylinder 15.6: no peer line gives Ackland's superior part's +28.5 mm at 10 deg"
  - name: subscapularis_middle_r
    strand_of: subscapularis_r
    path: [subscapularis_middle_origin_r, {wrap: humeral_head_r, sidesite: subscapularis_head_side_r}, subscapularis_middle_insertion_r]
    volume: {volume_cm3: 37.91, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): subscapularis 120 ml x the SETH Fmax*l_opt share of Subscapularis_M, 45.31/143.41 (S 540.4 N x 0.0676 m, M 609.0 N x 0.0744 m, I 854.0 N x 0.0721 m); l_opt 0.08 m"}
    pennation_deg: 4.0
    paper_fmax_n: 131.750
    source: "SETH Subscapularis_M: its origin and insertion, wrapped on the anterior side of the fitted humeral head humeral_head_r (Seth's hhead, radius 24.5 mm against 24.2; subscapularis_head_side_r) without Seth's scapula-fixed cylinder (MuJoCo takes one wrap between two sites). Measured over GH flexion and abduction 0-150 deg x axial rotation -60..+60 deg (110 poses, scapula at the reference), the strands' paths run at most 8.1 mm inside the scapula mesh (the glenoid neck, which Seth's cylinder keeps them off; 21-31 poses over 3 mm) and at most 2.8 mm inside the humerus; the MS single path ran 6.1 mm inside the humerus (21 poses over 3 mm); straight, or on the MS SUBSCAP sphere, they ran 10-15 mm inside the humerus, and on Seth's cylinder alone 13 mm. The subscapularis has superior, middle and inferior parts whose moment arms differ in sign (Ackland et al. 2008: at 10 deg of abduction the superior part abducts +5.0 mm and the inferior adducts -2.5; at 10 deg of flexion the superior flexes +28.5 mm, the inferior +9.5), which one line cannot take, so it is three strands as Seth 2019 models it, the volume, and the paper's 417 N (paper_fmax_n), shared by Seth's Fmax*l_opt shares as for the serratus, rhomboids and trapezius; the MS SUBSC single path (origin SUBSC-P3 with the scapula-fixed via SUBSC-P2) had 8.3 mm RMS against Ackland's abduction mean and 14.5 in flexion. Ackland abduction: the strands' mean follows Ackland's (3.0 mm RMS), but their order at 10 deg is the reverse of the sub-regions' (superior -2.3, middle +1.9, inferior +4.5 mm against +5.0, +0.5, -2.5). MoBL abduction: MoBL's single SUBSC abducts up to about 60 deg (+11.7 mm at 20 deg), where Ackland's mean and the strands adduct from about 20 deg. Ackland flexion: the strands follow MoBL (1.8 mm RMS), rising from -1.3 mm at 10 deg to +10.1 at 120 (every strand rises: superior +2.3 to +11.2, inferior -6.0 to +8.7), against Ackland's mean +19.7 falling to -3.0; straight or on the MS SUBSCAP sphere they gave 13.0 mm RMS and on Seth's scapula-fixed cylinder 15.6: no peer line gives Ackland's superior part's +28.5 mm at 10 deg"
  - name: subscapularis_inferior_r
    strand_of: subscapularis_r
    path: [subscapularis_inferior_origin_r, {wrap: humeral_head_r, sidesite: subscapularis_head_side_r}, subscapularis_inferior_insertion_r]
    volume: {volume_cm3: 51.52, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): subscapularis 120 ml x the SETH Fmax*l_opt share of Subscapularis_I, 61.57/143.41 (S 540.4 N x 0.0676 m, M 609.0 N x 0.0744 m, I 854.0 N x 0.0721 m); l_opt 0.08 m"}
    pennation_deg: 4.0
    paper_fmax_n: 179.030
    source: "SETH Subscapularis_I: its origin and insertion, wrapped on the anterior side of the fitted humeral head humeral_head_r (Seth's hhead, radius 24.5 mm against 24.2; subscapularis_head_side_r) without Seth's scapula-fixed cylinder (MuJoCo takes one wrap between two sites). Measured over GH flexion and abduction 0-150 deg x axial rotation -60..+60 deg (110 poses, scapula at the reference), the strands' paths run at most 8.1 mm inside the scapula mesh (the glenoid neck, which Seth's cylinder keeps them off; 21-31 poses over 3 mm) and at most 2.8 mm inside the humerus; the MS single path ran 6.1 mm inside the humerus (21 poses over 3 mm); straight, or on the MS SUBSCAP sphere, they ran 10-15 mm inside the humerus, and on Seth's cylinder alone 13 mm. The subscapularis has superior, middle and inferior parts whose moment arms differ in sign (Ackland et al. 2008: at 10 deg of abduction the superior part abducts +5.0 mm and the inferior adducts -2.5; at 10 deg of flexion the superior flexes +28.5 mm, the inferior +9.5), which one line cannot take, so it is three strands as Seth 2019 models it, the volume, and the paper's 417 N (paper_fmax_n), shared by Seth's Fmax*l_opt shares as for the serratus, rhomboids and trapezius; the MS SUBSC single path (origin SUBSC-P3 with the scapula-fixed via SUBSC-P2) had 8.3 mm RMS against Ackland's abduction mean and 14.5 in flexion. Ackland abduction: the strands' mean follows Ackland's (3.0 mm RMS), but their order at 10 deg is the reverse of the sub-regions' (superior -2.3, middle +1.9, inferior +4.5 mm against +5.0, +0.5, -2.5). MoBL abduction: MoBL's single SUBSC abducts up to about 60 deg (+11.7 mm at 20 deg), where Ackland's mean and the strands adduct from about 20 deg. Ackland flexion: the strands follow MoBL (1.8 mm RMS), rising from -1.3 mm at 10 deg to +10.1 at 120 (every strand rises: superior +2.3 to +11.2, inferior -6.0 to +8.7), against Ackland's mean +19.7 falling to -3.0; straight or on the MS SUBSCAP sphere they gave 13.0 mm RMS and on Seth's scapula-fixed cylinder 15.6: no peer line gives Ackland's superior part's +28.5 mm at 10 deg"
  - name: teres_minor_r
    path: [teres_minor_origin_r, teres_minor_via1_r, {wrap: humeral_head_r, sidesite: teres_minor_side1_r}, teres_minor_insertion_r]
    volume: {volume_cm3: 21.672, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): teres_minor 21.672 ml; l_opt 0.07 m"}
    pennation_deg: 2.0
    paper_fmax_n: 79.6
    source: "MS TMIN path (MoBL). MS leaves its head wrap INFSP_and_TMIN_hum_head_ellipsoid_TMIN (a head sphere, r 0.025) commented out, TMIN-P1 lying inside it; here it wraps on the head sphere humeral_head_r with the insertion lifted outside it (on MS infsp_new_cylinder, as before, the insertion lies inside the cylinder, the wrap never engaged and the path cut the humeral head up to 8.7 mm deep in 90 deg GH flexion); its side site is posterolateral (see teres_minor_side1_r)"
  - name: teres_major_r
    path: [teres_major_origin_r, teres_major_via1_r, {wrap: teres_major_sphere_r, sidesite: teres_major_side1_r}, teres_major_via2_r, {wrap: teres_lat_cyl_r, sidesite: teres_major_side2_r}, teres_major_insertion_r]
    volume: {volume_cm3: 30.0, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): teres_major 30 ml; l_opt 0.1 m"}
    pennation_deg: 2.0
    paper_fmax_n: 98.5
    source: "MS TMAJ path (MoBL). Ackland abduction, Ackland flexion: follows MoBL (0.0 mm RMS): the sign is right throughout, 10.0 and 12.2 mm RMS from Ackland (up to 14 mm too small at 90 deg abduction, 11 mm too large at 10 deg flexion); no source-backed reason to move the MoBL points"
  - name: pectoralis_major_clavicular_r
    path: [pectoralis_major_clavicular_origin_r, {wrap: pectoralis_clavicular_sphere_r, sidesite: pectoralis_major_clavicular_side1_r}, pectoralis_major_clavicular_via1_r, pectoralis_major_clavicular_insertion_r]
    volume: {volume_cm3: 31.2, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): pectoralis_major_clavicular_part 31.2 ml; l_opt 0.12 m"}
    pennation_deg: 5.0
    paper_fmax_n: 176.0
    source: "MS PECM1 path (MoBL) without its via PECM1-P3 (24 mm anterior of the clavicle, muscle bulk). Ackland flexion: follows MoBL (2.6 mm RMS): 7 mm at 10 deg falling to -6 at 120 vs Ackland 13 rising to 52; the path is held on the humerus-fixed PECM1-P2 in front of the head, which rotates over the top in flexion, but without it the arm stays below 9 mm too (measured): Ackland's line runs far in front of the head, over the broad clavicular origin, which one line cannot take (the 50 mm gap between the two references named in issue 9). No public model's path comes near Ackland either, measured on our bones by tools/clavicular_flexor_peers.py (GH-only flexion, girdle at the reference; moment arm in mm at 10/30/60/90/120 deg, then RMS vs Ackland's mean 13/35.5/52.5/51/44.5): Seth 2019 PectoralisMajorClavicle_S (opensim-core ThoracoscapularShoulderModel.osim, commit 2d55a535; its Thorax ellipsoid never acts) 13/14/12/6/-2, 35.4; MoBL 4.1 PECM1 with its shoulder_elv-driven moving points (pyomeca/biobuddy MOBL_ARMS_41.osim, commit 3f598b39; its quadrant-constrained PEC1hh and PEC12hum wraps not evaluated) 15/6/-2/-9/-21, 48.4; myo-sim's MoBL PECM1 (the MoBL rows) 44.1; Wu 2016 PECM1 (biobuddy Wu_Shoulder_Model_via_points.osim, commit 3f598b39) 15/12.5/5/-4/-12, 42.3; DAS4 pect_maj_c_1 and _2 (AbdnBiomechEng/arm-model das4_v4.osim, commit 9fa46153; insertions 89 and 54 mm down the humerus from its frame origin at the head centre, on our origin; its shaft cylinder ter_lat_pec never acts) 20/21/17/7/-6, 34.6 and 15/15/10/2.5/-6, 37.8; this path 42.4. None holds the line in front of the head with a wrap, and with this insertion no path can reach Ackland: a path's flexion moment arm is that of the segment leaving the humerus, at most the distance of its humerus end from the flexion axis, 44.6 mm for the insertion (MS PECM1-P1; 29.0 for PECM1-P2, 26.2 for the head sphere), under Ackland's 51-52.5 at 60-90 deg"
  - name: pectoralis_major_sternocostal_r
    path: [pectoralis_major_sternocostal_origin_r, {wrap: thorax_sphere_r, sidesite: pectoralis_major_sternocostal_side1_r}, pectoralis_major_sternocostal_via1_r, {wrap: pectoralis_head_sphere_r}, pectoralis_major_sternocostal_via2_r, {wrap: pectoralis_cyl_r, sidesite: pectoralis_major_sternocostal_side2_r}, pectoralis_major_sternocostal_insertion_r]
    volume: {volume_cm3: 78.0, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): pectoralis_major_thoracic_part 78 ml; l_opt 0.12 m"}
    pennation_deg: 5.0
    paper_fmax_n: 445.0
    source: "MS PECM2+PECM3 (MoBL), merged by the mean rule; wraps of PECM2 (larger MS Fmax 570.7 N vs 418.1 N). Ackland abduction, Ackland flexion: follows MoBL (0.9/1.0 mm RMS from the PECM2/PECM3 mean): 27 mm more adductor than Ackland at 10 deg, and a flexor (+10 mm) at 10 deg that becomes a strong extensor (-30) past 60 deg where Ackland's middle part flexes and its inferior part extends (mean -5 to -10); the merged single path cannot take both sub-regions (strands: compiler work)"
  - name: latissimus_dorsi_r
    path: [latissimus_dorsi_origin_r, latissimus_dorsi_via1_r, latissimus_dorsi_via2_r, latissimus_dorsi_via3_r, {wrap: humerus_cyl_r}, latissimus_dorsi_via4_r, latissimus_dorsi_insertion_r]
    volume: {volume_cm3: 119.28, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): latissimus_dorsi 119.28 ml; l_opt 0.14 m"}
    pennation_deg: 0.0
    paper_fmax_n: 197.0
    source: "MS LAT1+LAT2+LAT3 (MoBL), merged by the mean rule; wrap humerus_cyl_r as in LAT2 (largest MS Fmax 535.4 N). MS also wraps via4 -> insertion on TMAJ_LAThum_cylinder (teres_lat_cyl_r, r 7 mm, inside the humeral metaphysis: the tangent from it ran 5.2 mm inside the bone); left out, the straight via4 -> insertion segment (both on the humerus, so in every pose) clears the bone. Ackland flexion: follows MoBL (0.5 mm RMS): -35 mm at 10 deg vs Ackland -3.5 to -13 (sub-regions): the MoBL via points over the ribs and the inferior angle hold the path far behind the GH centre with the arm at the side; kept (Ackland abduction passes) for want of a source-backed alternative"
  - name: pectoralis_minor_r
    path: [pectoralis_minor_origin_r, pectoralis_minor_insertion_r]
    volume: {volume_cm3: 27.424, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): pectoralis_minor 27.424 ml; l_opt 0.08 m"}
    pennation_deg: 5.0
    paper_fmax_n: 23.0
    source: "WU PMN coracoid insertion; rib origin SETH PectoralisMinor (see pectoralis_minor_origin_r)"
  - name: serratus_anterior_superior_r
    strand_of: serratus_anterior_r
    path: [serratus_anterior_superior_origin_r, {wrap: thorax_cylinder_superior_r}, serratus_anterior_superior_insertion_r]
    volume: {volume_cm3: 16.71, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): serratus_anterior 83.439 ml x the SETH Fmax*l_opt share of SerratusAnterior_S, 36.65/183.02 (S 387.8 N x 0.0945 m, M 508 N x 0.1538 m, I 430 N x 0.1587 m); l_opt 0.073 m (AMMR's volume is its PCSA 11.43 cm2, 6 elements x 190.5 mm2 'VU study', x this l_opt)"}
    pennation_deg: 0.0
    paper_fmax_n: 8.010
    source: "SETH SerratusAnterior_S: its origin and insertion, wrapped round the lateral chest wall on its cylinder standing for Seth's thorax ellipsoid at the strand's height (thorax_cylinder_<part>_r). Serratus anterior is three parts with different lines of action (superior to the superior angle, middle to the medial border, inferior to the inferior angle: Gray's Anatomy, 41st ed., ch. 46; Seth 2019 and WU SRA1-3 model three), so it is three strands, the volume shared by Seth's Fmax*l_opt shares as for the rhomboids and trapezius; the earlier single WU SRA1-3 mean path kinked 54 deg at a thorax-fixed via point and turned into a downward rotator at +30 deg of upward rotation and a retractor at +30 deg of protraction. paper_fmax_n: the paper's one serratus row (40.0 N) by the same shares, as in specs/shoulder-paper-forces.yaml"
  - name: serratus_anterior_middle_r
    strand_of: serratus_anterior_r
    path: [serratus_anterior_middle_origin_r, {wrap: thorax_cylinder_middle_r}, serratus_anterior_middle_insertion_r]
    volume: {volume_cm3: 35.62, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): serratus_anterior 83.439 ml x the SETH Fmax*l_opt share of SerratusAnterior_M, 78.13/183.02 (S 387.8 N x 0.0945 m, M 508 N x 0.1538 m, I 430 N x 0.1587 m); l_opt 0.073 m (AMMR's volume is its PCSA 11.43 cm2, 6 elements x 190.5 mm2 'VU study', x this l_opt)"}
    pennation_deg: 0.0
    paper_fmax_n: 17.076
    source: "SETH SerratusAnterior_M: its origin and insertion, wrapped round the lateral chest wall on its cylinder standing for Seth's thorax ellipsoid at the strand's height (thorax_cylinder_<part>_r). Serratus anterior is three parts with different lines of action (superior to the superior angle, middle to the medial border, inferior to the inferior angle: Gray's Anatomy, 41st ed., ch. 46; Seth 2019 and WU SRA1-3 model three), so it is three strands, the volume shared by Seth's Fmax*l_opt shares as for the rhomboids and trapezius; the earlier single WU SRA1-3 mean path kinked 54 deg at a thorax-fixed via point and turned into a downward rotator at +30 deg of upward rotation and a retractor at +30 deg of protraction. Seth upward_rotation, Seth elevation: open, 14.3 and 20.2 mm RMS (limits 10 and 10.8); the whole serratus (the mean of the three strands) passes upward rotation (5.2 mm) and protraction (12.4 mm) but not Seth elevation (12.7 mm RMS, limit 10), for this strand's reason: the insertion, on the costal surface of the medial border, lies 1.5 mm inside the cylinder at the reference (our scapula sits deeper in the rib cage than Seth's thorax surface, see issue 9's scapulothoracic contact), and MuJoCo skips a wrap whose end lies inside it, so the moment arm jumps where the insertion comes out (between 0 and +5 deg of upward rotation, -20 and -15 deg of elevation)"
  - name: serratus_anterior_inferior_r
    strand_of: serratus_anterior_r
    path: [serratus_anterior_inferior_origin_r, {wrap: thorax_cylinder_inferior_r}, serratus_anterior_inferior_insertion_r]
    volume: {volume_cm3: 31.11, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): serratus_anterior 83.439 ml x the SETH Fmax*l_opt share of SerratusAnterior_I, 68.24/183.02 (S 387.8 N x 0.0945 m, M 508 N x 0.1538 m, I 430 N x 0.1587 m); l_opt 0.073 m (AMMR's volume is its PCSA 11.43 cm2, 6 elements x 190.5 mm2 'VU study', x this l_opt)"}
    pennation_deg: 0.0
    paper_fmax_n: 14.914
    source: "SETH SerratusAnterior_I: its origin and insertion, wrapped round the lateral chest wall on its cylinder standing for Seth's thorax ellipsoid at the strand's height (thorax_cylinder_<part>_r). Serratus anterior is three parts with different lines of action (superior to the superior angle, middle to the medial border, inferior to the inferior angle: Gray's Anatomy, 41st ed., ch. 46; Seth 2019 and WU SRA1-3 model three), so it is three strands, the volume shared by Seth's Fmax*l_opt shares as for the rhomboids and trapezius; the earlier single WU SRA1-3 mean path kinked 54 deg at a thorax-fixed via point and turned into a downward rotator at +30 deg of upward rotation and a retractor at +30 deg of protraction. Seth protraction, Seth elevation: open, 26.0 and 21.3 mm RMS (limits 21.1 and 10.5): the protractor arm is 15-40 mm and the elevator arm 10-25 mm smaller than Seth's; the insertion sits 15.6 mm anterior of Seth's point (on the costal surface of our inferior angle, where the muscle attaches; Seth's point lies 6 mm behind our angle) and inside the cylinder from -20 to +2 deg, the same cause as the middle strand's"
  - name: levator_scapulae_r
    path: [levator_scapulae_origin_r, levator_scapulae_insertion_r]
    volume: {volume_cm3: 34.41, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): levator_scapulae 34.41 ml; l_opt 0.1 m"}
    pennation_deg: 5.0
    paper_fmax_n: 22.2
    source: "WU LVS superior-angle insertion; cervical origin SETH LevatorScapulae (see levator_scapulae_origin_r)"
  - name: rhomboid_minor_r
    path: [rhomboid_minor_origin_r, rhomboid_minor_insertion_r]
    volume: {volume_cm3: 15.24, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): rhomboideus 51.469 ml (both rhomboids), split by the SETH Fmax*l_opt share Rhomboideus_S/(S+I) = 19.74/66.67; l_opt 0.068 m"}
    pennation_deg: 5.0
    paper_fmax_n: 35.2
    source: "WU RMN insertion (medial border at the spine root, 4 mm from the ISB landmark TS; Seth's point lies 13 mm below it); origin SETH on C7 (see rhomboid_minor_origin_r). Seth upward_rotation: 14.1 mm RMS (limit 15.9), but the sign differs at -15 deg (+10 vs Seth -11 mm): with the insertion at the spine root rather than 13 mm lower, the line crosses the AC upward-rotation axis about 5 deg earlier; kept, as the insertion is anatomical (open)"
  - name: rhomboid_major_r
    path: [rhomboid_major_origin_r, rhomboid_major_insertion_r]
    volume: {volume_cm3: 36.23, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): rhomboideus 51.469 ml split by the SETH Fmax*l_opt share Rhomboideus_I/(S+I) = 46.93/66.67; l_opt 0.068 m"}
    pennation_deg: 5.0
    paper_fmax_n: 30.0
    source: "WU RMJ1+RMJ2 origin (spinous processes T2-T5), merged by the mean rule; insertion SETH Rhomboideus_I near the inferior angle (see rhomboid_major_insertion_r)"
  - name: trapezius_descending_r
    path: [trapezius_descending_origin_r, trapezius_descending_insertion_r]
    volume: {volume_cm3: 87.3, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): trapezius_clavicular_part 87.3 ml; l_opt 0.1 m; what AMMR's number is: its MuscleVolume is its PCSA x element count x l_opt (the file's header: hard-coded PCSA converted to volumes), and before commit 3fe0af26 all 12 of its trapezius elements, 6 clavicular and 6 scapular, carried one PCSA, 145.5 mm2 ('VU study', Muscle-parameters-shoulder-simple.any), so its clavicular:scapular split (87.3:87.3 ml) follows its element counts. Klein Breteler et al. 1999 (J Biomech 32:1191; via DAS3, AbdnBiomechEng/arm-model das4_v4.osim, whose Fmax x 1.40 are Seth 2019's for every scapulothoracic muscle) give the clavicular part 13.6 % of the trapezius Fmax*l_opt (DAS3 trap_clav 22.9 of 167.8 N m; 9.8 % by Seth's, whose TrapeziusClavicle_S repeats TrapeziusScapula_S's l_opt 0.1127 m); Johnson et al. 1994 (Clin Biomech 9:44) found the fascicles from C7, T1 and the lower half of the ligamentum nuchae (these insert on the clavicle) the largest by volume; WU (pyomeca/biobuddy Wu_Shoulder_Model_via_points.osim) gives TRP1 22.7 % (280.6 N x 0.1032 m of 127.3 N m). Sources disagree on the split, so AMMR's stays"}
    pennation_deg: 10.0
    paper_fmax_n: 2626.0
    source: "WU TRP1 (the WU element that inserts on the clavicle, as the paper's descending part does)"
  - name: trapezius_transverse_r
    path: [trapezius_transverse_origin_r, trapezius_transverse_insertion_r]
    volume: {volume_cm3: 65.43, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): trapezius_scapular_part 87.3 ml x SETH Fmax*l_opt share (TrapeziusScapula_S+_M)/(S+M+I) = 156.7/209.1; l_opt 0.1 m"}
    pennation_deg: 10.0
    paper_fmax_n: 32.1
    source: "WU TRP2+TRP3 (both insert on the scapula: acromion and spine), merged by the mean rule. Seth upward_rotation: 4.7 mm RMS, but the sign differs at 0 deg (0 vs Seth +5 mm: the line runs through the AC axis a few mm from Seth's). Seth elevation: 13.9 mm RMS, about 15 mm below the mean of Seth's TrapeziusScapula_S and _M in every pose (-6..12 vs 9..27): the mean of the acromial and spinal insertions lies lower on the scapula than Seth's. Both open"
  - name: trapezius_ascending_r
    path: [trapezius_ascending_origin_r, trapezius_ascending_insertion_r]
    volume: {volume_cm3: 21.87, source: "AMMR ArmModelMuscleParameters.any (AMMR 2.2 arm data: VU Amsterdam shoulder study and the sources in its header): trapezius_scapular_part 87.3 ml x SETH Fmax*l_opt share TrapeziusScapula_I/(S+M+I) = 52.4/209.1; l_opt 0.1 m"}
    pennation_deg: 10.0
    paper_fmax_n: 48.2
    source: "WU TRP4. Seth upward_rotation: open, 10.4 mm RMS at a limit of 10.4 mm: it follows Seth within 6 mm up to +10 deg, then falls faster (-2 vs +15 mm at +30 deg, -25 vs -1 in the 120-deg arm-raised pose)"
  - name: platysma_r
    path: [platysma_origin_r, platysma_insertion_r]
    volume: {volume_cm3: 12.0, source: "estimate, no cadaver volume found: sheet area ~150 cm2 per side (about 0.15 m from clavicle to mandible x 0.10 m wide) x 0.8 mm resting thickness (Calomeni et al. 2024 Aesthet Surg J 44:233, ultrasound: contraction adds 0.33 mm = 37.9 %, i.e. about 0.87 mm at rest)"}
    pennation_deg: 0.0
    paper_fmax_n: 799.0
    source: "digitised on our meshes from anatomy (no public model has platysma); the paper attaches it thorax -> clavicle"

# Contacts (issue 9): collision geoms on the bones, each colliding only with the geoms in its `against`
# (MuJoCo <contact><pair>, frictionless), nothing else. Fitted to the meshes at the reference pose by
# tools/fit_scapulothoracic_contacts.py (rerun it after changing a mesh or the reference pose; its docstring
# states the rule):
# - rib_hull: the convex hull of the rib mesh (`type: hull`; MuJoCo collides a mesh geom as its convex hull).
#   The penetration goal is measured against the same hull (shoulder_runtime.contact), so the contact
#   surface is the measured surface. It replaces a least-squares ellipsoid (RMS 9.5 mm to the hull) that lay
#   inside the lower ribs where the cage is widest and let the elbow (15.1 mm) and the lower medial border
#   (11.75 mm) into the hull in shoulder-experiments --quick.
# - scapula spheres at its mesh vertices: the scapular plane (two principal axes of the vertices) cut into
#   25 mm cells, each giving its vertex nearest the hull (30 points: medial border, angles, costal surface,
#   neck, spine; with only those within 30 mm of the ribs, the neck entered them 20.7 mm in a passive fall of
#   the no-ligaments model), plus the medial border's most medial vertex in every 15 mm band of height (8
#   points: the border leads into the ribs when the girdle protracts; with the cells alone it entered the hull
#   11.8 mm at 38 deg of SC protraction in the static tracking run). Three or four points (Garner & Pandy 1999's AI / TS, the superior angle,
#   the neck) let the medially convex border and the bulging costal surface into the hull between them.
#   Each sphere's radius is the soft-tissue layer between scapula and ribs (serratus anterior,
#   subscapularis; Garner & Pandy 1999, Comput Methods Biomech Biomed Engin 2:107, rest the scapula on the
#   thorax surface): the scapula mesh's smallest gap to the hull at the reference pose, 5.9 mm.
# - humerus: a capsule on the shaft axis over the middle 60 % of the mesh enclosing the shaft (radius the largest
#   distance of those vertices from the axis, 16.9 mm), the humeral head (the compiler's head fit, as the wrap
#   humeral_head_r) and a 3 mm point contact on the medial epicondyle (34.6 mm off the shaft axis; the lateral
#   one faces away from the ribs, 79 mm from them at the reference). No tissue layer (the arm's own soft tissue
#   is not modelled). Not the humerus mesh's hull: its medial face spans the head and the medial epicondyle and
#   lies 0.7 mm inside the rib hull at the reference, so it blocked GH flexion (-0.8 deg) and external rotation
#   (-6.8 deg) in shoulder-anatomy.
# - acromion: a capsule through the acromion (its fit is in its source), against the humeral shaft capsule
#   only. Without it the shaft's upper end went 5.8 mm past the acromion's underside when MPC abduction took
#   the humerus 162 deg from the scapula (shoulder-experiments --quick, rom abduction). It is not fitted to
#   the greater tuberosity: on these meshes the tuberosity never meets the acromion below 120 deg of GH
#   abduction (smallest gap 1.3 mm, tools/subacromial_clearance.py), so a tuberosity pair would not stop the
#   passive probes and would only be as near as its fit made it.
# The girdle stays free (no rhythm constraint); the no-ligaments variant keeps the contacts.
contacts:
  - name: rib_hull
    bone: thorax
    type: hull
    mesh: thorax.stl
    source: "convex hull of thorax.stl (the ribs, as the thorax draws it): the surface the penetration goal is measured against; scapulothoracic contact after Garner & Pandy 1999 and Seth et al. 2019, on the ribs' hull instead of a fitted ellipsoid"
  - {name: scapula_contact_1_r, bone: scapula_r, type: sphere, pos: [0.00084, -0.00407, 0.00104], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 77.7 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_2_r, bone: scapula_r, type: sphere, pos: [-0.00493, 0.00309, -0.00448], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 76.4 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_3_r, bone: scapula_r, type: sphere, pos: [0.00838, -0.0419, -0.02547], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 39.5 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_4_r, bone: scapula_r, type: sphere, pos: [0.01128, -0.04168, -0.02976], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 37.7 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_5_r, bone: scapula_r, type: sphere, pos: [-0.00341, -0.01823, -0.03465], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 42.3 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_6_r, bone: scapula_r, type: sphere, pos: [-0.02499, -0.05171, -0.02083], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 32.1 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_7_r, bone: scapula_r, type: sphere, pos: [-0.01857, -0.02868, -0.04104], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 26.2 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_8_r, bone: scapula_r, type: sphere, pos: [-0.01849, -0.02563, -0.04666], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 24.3 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_9_r, bone: scapula_r, type: sphere, pos: [-0.04959, -0.05286, -0.02693], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 29.1 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_10_r, bone: scapula_r, type: sphere, pos: [-0.05102, -0.05352, -0.0331], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 24.0 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_11_r, bone: scapula_r, type: sphere, pos: [-0.04774, -0.01663, -0.06045], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 17.9 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_12_r, bone: scapula_r, type: sphere, pos: [-0.05179, -0.01052, -0.07068], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 14.8 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_13_r, bone: scapula_r, type: sphere, pos: [-0.0535, 0.00885, -0.08552], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 19.2 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_14_r, bone: scapula_r, type: sphere, pos: [-0.06582, -0.06118, -0.03648], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 22.7 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_15_r, bone: scapula_r, type: sphere, pos: [-0.07063, -0.06438, -0.04438], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 17.2 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_16_r, bone: scapula_r, type: sphere, pos: [-0.06877, -0.0275, -0.06789], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 15.0 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_17_r, bone: scapula_r, type: sphere, pos: [-0.07202, -0.02664, -0.0755], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 12.0 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_18_r, bone: scapula_r, type: sphere, pos: [-0.06946, -0.00678, -0.09018], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 12.9 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_19_r, bone: scapula_r, type: sphere, pos: [-0.0797, -0.07359, -0.0486], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 15.2 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_20_r, bone: scapula_r, type: sphere, pos: [-0.0863, -0.06555, -0.06154], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 12.9 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_21_r, bone: scapula_r, type: sphere, pos: [-0.08606, -0.05026, -0.08045], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 8.2 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_22_r, bone: scapula_r, type: sphere, pos: [-0.07529, -0.02716, -0.08299], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 8.8 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_23_r, bone: scapula_r, type: sphere, pos: [-0.07603, -0.00497, -0.09853], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 14.5 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_24_r, bone: scapula_r, type: sphere, pos: [-0.09506, -0.09647, -0.07038], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 9.9 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_25_r, bone: scapula_r, type: sphere, pos: [-0.09263, -0.07311, -0.07688], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 8.4 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_26_r, bone: scapula_r, type: sphere, pos: [-0.09065, -0.05404, -0.09534], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 5.9 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_27_r, bone: scapula_r, type: sphere, pos: [-0.09148, -0.04317, -0.09794], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 10.7 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_28_r, bone: scapula_r, type: sphere, pos: [-0.1, -0.11363, -0.08339], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 10.1 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_29_r, bone: scapula_r, type: sphere, pos: [-0.09748, -0.07865, -0.09244], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 9.3 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_30_r, bone: scapula_r, type: sphere, pos: [-0.10166, -0.08209, -0.10295], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex nearest the rib hull in its 25 mm cell of the scapular plane (reference gap 13.1 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_31_r, bone: scapula_r, type: sphere, pos: [-0.10405, -0.11319, -0.09277], radius: 0.0059, against: [rib_hull], source: "scapula.stl medial border, its most medial vertex in a 15 mm band of height (reference gap 12.9 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_32_r, bone: scapula_r, type: sphere, pos: [-0.10494, -0.09919, -0.09778], radius: 0.0059, against: [rib_hull], source: "scapula.stl medial border, its most medial vertex in a 15 mm band of height (reference gap 15.0 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_33_r, bone: scapula_r, type: sphere, pos: [-0.10106, -0.07442, -0.10314], radius: 0.0059, against: [rib_hull], source: "scapula.stl medial border, its most medial vertex in a 15 mm band of height (reference gap 13.2 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_34_r, bone: scapula_r, type: sphere, pos: [-0.09524, -0.05627, -0.10578], radius: 0.0059, against: [rib_hull], source: "scapula.stl medial border, its most medial vertex in a 15 mm band of height (reference gap 9.3 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_35_r, bone: scapula_r, type: sphere, pos: [-0.09182, -0.04019, -0.10264], radius: 0.0059, against: [rib_hull], source: "scapula.stl medial border, its most medial vertex in a 15 mm band of height (reference gap 12.1 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_36_r, bone: scapula_r, type: sphere, pos: [-0.08943, -0.03181, -0.10279], radius: 0.0059, against: [rib_hull], source: "scapula.stl medial border, its most medial vertex in a 15 mm band of height (reference gap 13.1 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_37_r, bone: scapula_r, type: sphere, pos: [-0.08364, -0.0168, -0.10042], radius: 0.0059, against: [rib_hull], source: "scapula.stl medial border, its most medial vertex in a 15 mm band of height (reference gap 14.2 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_38_r, bone: scapula_r, type: sphere, pos: [-0.06431, 0.01007, -0.09152], radius: 0.0059, against: [rib_hull], source: "scapula.stl medial border, its most medial vertex in a 15 mm band of height (reference gap 19.0 mm); radius = the scapulothoracic soft-tissue layer (tools/fit_scapulothoracic_contacts.py)"}
  - {name: scapula_contact_inferior_angle_lateral_r, bone: scapula_r, type: sphere, pos: [-0.099641, -0.114932, -0.062157], radius: 0.0059, against: [rib_hull], source: "scapula.stl vertex on the lateral edge of the inferior angle, 21 mm from the nearest fitted contact (24 and 28): with the scapula upward-rotated and tilted it was the deepest point inside the rib hull, 5.7 mm (experiments, rhythm flexion without ligaments, trial 5, left side, at 3.8 s), so the tool's one-vertex-per-cell rule left the inferior angle's lateral edge uncovered; radius = the scapulothoracic soft-tissue layer"}
  - name: humerus_shaft_r
    bone: humerus_r
    type: capsule
    from: [0.00259, -0.23813, -0.00784]
    to: [0.00131, -0.04213, -0.00013]
    radius: 0.01686
    against: [rib_hull]
    source: "humerus.stl shaft axis (principal axis of the mesh) from 20 % to 80 % of its length; radius = the largest distance of those vertices from the axis, so that the capsule encloses the shaft (with their median, 10.0 mm, the shaft's wider side reached 5.3 mm into the rib hull); 11.7 mm clear of rib_hull at the reference"
  - name: humeral_head_contact_r
    bone: humerus_r
    type: sphere
    pos: [0.0004, -0.0012, 0.0024]
    radius: 0.0242
    against: [rib_hull]
    source: "the humeral head as the compiler fits it (the wrap humeral_head_r: least-squares sphere to the humerus.stl head): the head meets the chest wall when the girdle is depressed and protracted"
  - name: humerus_medial_epicondyle_r
    bone: humerus_r
    type: sphere
    pos: [-0.00266, -0.28308, -0.04381]
    radius: 0.003
    against: [rib_hull]
    source: "humerus.stl medial epicondyle: beyond the shaft capsule's distal end, the vertex farthest off the shaft axis on the side facing the ribs (34.6 mm off it, 27.7 mm from rib_hull at the reference); a point contact of 3 mm: it reached 15.1 mm into the rib hull past the shaft capsule (shoulder-experiments --quick, static tracking)"
  - name: acromion_r
    bone: scapula_r
    type: capsule
    from: [-0.05716, -0.00596, -0.01722]
    to: [-0.00185, 0.00039, 0.0062]
    radius: 0.00623
    against: [humerus_shaft_r]
    source: "the acromion: scapula.stl vertices more than 20 mm above the GH centre and less than 35 mm medial of it; axis = their principal axis through their centroid (moved to mid-thickness), ends at their extremes along it, radius = half their 5-95 % extent across (the thickness) (tools/fit_scapulothoracic_contacts.py); against the humeral shaft only, which under MPC abduction reached 5.8 mm past the acromion's underside (humerus 162 deg from the scapula, tools/subacromial_clearance.py finds no tuberosity contact below 120 deg)"
