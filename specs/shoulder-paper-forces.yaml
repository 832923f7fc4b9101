# The default model with the paper's own maximum muscle forces: Table III ("Maximum muscle forces
# in the musculoskeletal model", column EMF) of Sahara et al., "Construction of Musculoskeletal
# Simulation for Shoulder Complex with Ligaments and Its Validation via Model Predictive Control".
# Everything else (bones, paths, volumes, ligaments) is specs/shoulder.yaml's; this file only fixes
# each muscle's Fmax (`fmax_n`), so experiment 4 can tell the paper's force distribution from its model.
#
# Mapping (Table III row -> our muscle; the left side is mirrored from these). Table III has exactly
# one row per anatomical muscle of ours (serratus anterior is three strands, below); its "AMF" column is their mean, 276.9 N (5537.8 N / 20).
# - "pectoralis major" and "pectoralis major pars clavicularis" are two rows, so "pectoralis major"
#   is the rest of the muscle: our pectoralis_major_sternocostal_r (the paper's Table II splits it the
#   same way). This is the one row whose name does not say the part by itself.
# - The three deltoid rows map to the part of the same name; "acriminalis" is the paper's spelling
#   of acromialis (our deltoid_acromial_r, two strands), "scaplulae" its spelling of scapulae.
# - The trapezius parts: descending -> trapezius_descending_r (the part inserting on the clavicle),
#   transverse -> trapezius_transverse_r, ascending -> trapezius_ascending_r.
# The same numbers stand in the default spec as `paper_fmax_n` (for comparison); here they are the
# model's forces. Both builds (`--variant averaged` too) must reproduce Table III: tests/compose.rs.
extends: shoulder.yaml
name: shoulder-paper-forces
modify:
  muscles:
    - {name: deltoid_clavicular_r, fmax_n: 118.0, fmax_n_source: "Sahara et al., Table III, EMF of \"deltoideus pars clavicularis\""}
    # The acromial row (32.4 N) over our two acromial strands, by their equal volume shares.
    - {name: deltoid_acromial_anterior_r, fmax_n: 16.2, fmax_n_source: "Sahara et al., Table III, EMF of \"deltoideus pars acriminalis [sic: acromialis]\" 32.4 N x the strand's volume share 1/2"}
    - {name: deltoid_acromial_posterior_r, fmax_n: 16.2, fmax_n_source: "Sahara et al., Table III, EMF of \"deltoideus pars acriminalis [sic: acromialis]\" 32.4 N x the strand's volume share 1/2"}
    - {name: deltoid_spinal_r, fmax_n: 32.6, fmax_n_source: "Sahara et al., Table III, EMF of \"deltoideus pars spinalis\""}
    - {name: supraspinatus_r, fmax_n: 146.0, fmax_n_source: "Sahara et al., Table III, EMF of \"supraspinatus\""}
    - {name: infraspinatus_r, fmax_n: 140.0, fmax_n_source: "Sahara et al., Table III, EMF of \"infraspinatus\""}
    - {name: subscapularis_superior_r, fmax_n: 106.220, fmax_n_source: "Sahara et al., Table III, EMF of \"subscapularis\" 417.0 N x Seth's share 36.53/143.41"}
    - {name: subscapularis_middle_r, fmax_n: 131.750, fmax_n_source: "Sahara et al., Table III, EMF of \"subscapularis\" 417.0 N x Seth's share 45.31/143.41"}
    - {name: subscapularis_inferior_r, fmax_n: 179.030, fmax_n_source: "Sahara et al., Table III, EMF of \"subscapularis\" 417.0 N x Seth's share 61.57/143.41"}
    - {name: teres_minor_r, fmax_n: 79.6, fmax_n_source: "Sahara et al., Table III, EMF of \"teres minor\""}
    - {name: teres_major_r, fmax_n: 98.5, fmax_n_source: "Sahara et al., Table III, EMF of \"teres major\""}
    - {name: pectoralis_major_clavicular_r, fmax_n: 176.0, fmax_n_source: "Sahara et al., Table III, EMF of \"pectoralis major pars clavicularis\""}
    - {name: pectoralis_major_sternocostal_r, fmax_n: 445.0, fmax_n_source: "Sahara et al., Table III, EMF of \"pectoralis major\""}
    - {name: latissimus_dorsi_r, fmax_n: 197.0, fmax_n_source: "Sahara et al., Table III, EMF of \"latissimus dorsi\""}
    - {name: pectoralis_minor_r, fmax_n: 23.0, fmax_n_source: "Sahara et al., Table III, EMF of \"pectoralis minor\""}
    # The paper's one serratus row (40.0 N) over our three strands, by the same Seth Fmax*l_opt
    # shares (36.65 : 78.13 : 68.24 of 183.02) that split the serratus volume in specs/shoulder.yaml.
    - {name: serratus_anterior_superior_r, fmax_n: 8.010, fmax_n_source: "Sahara et al., Table III, EMF of \"serratus anterior\" 40.0 N x Seth's share 36.65/183.02"}
    - {name: serratus_anterior_middle_r, fmax_n: 17.076, fmax_n_source: "Sahara et al., Table III, EMF of \"serratus anterior\" 40.0 N x Seth's share 78.13/183.02"}
    - {name: serratus_anterior_inferior_r, fmax_n: 14.914, fmax_n_source: "Sahara et al., Table III, EMF of \"serratus anterior\" 40.0 N x Seth's share 68.24/183.02"}
    - {name: levator_scapulae_r, fmax_n: 22.2, fmax_n_source: "Sahara et al., Table III, EMF of \"levator scaplulae [sic]\""}
    - {name: rhomboid_minor_r, fmax_n: 35.2, fmax_n_source: "Sahara et al., Table III, EMF of \"rhomboideus minor\""}
    - {name: rhomboid_major_r, fmax_n: 30.0, fmax_n_source: "Sahara et al., Table III, EMF of \"rhomboideus major\""}
    - {name: trapezius_descending_r, fmax_n: 2626.0, fmax_n_source: "Sahara et al., Table III, EMF of \"descending part of trapezius\""}
    - {name: trapezius_transverse_r, fmax_n: 32.1, fmax_n_source: "Sahara et al., Table III, EMF of \"transverse part of trapezius\""}
    - {name: trapezius_ascending_r, fmax_n: 48.2, fmax_n_source: "Sahara et al., Table III, EMF of \"ascending part of trapezius\""}
    - {name: platysma_r, fmax_n: 799.0, fmax_n_source: "Sahara et al., Table III, EMF of \"platysma\""}
