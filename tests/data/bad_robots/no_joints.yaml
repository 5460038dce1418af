# Bad robot file: an empty joint list.
name: bad-arm
units: rad
joints: []
