passages: 1
rail: {analysed_length_m: 0.03, run_in_length_m: 0.05}
creepage: {from_eq1: {contact_angle_deg: 95}}
