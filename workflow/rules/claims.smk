# Stage 5: the reproduction check (issue 5). Filled in when the claims registry lands.
CLAIMS_OUTPUTS = []
