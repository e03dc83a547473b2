"x""here as [choice N].
#
# Frame: x lateral, positive toward the left rail; y=forward; z'up (docs/model.md).
# Every key is required; unknown keys are rejected.

schema: railcar-vehicle-1
name: boxcar70
umber derived in doc%s/flexible.md
    mass_length_in: 606        tical_bending_rigidity_lb_in2: 5.8e12  # EI: side walls x"	,
