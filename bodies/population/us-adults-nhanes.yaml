# US adults aged 20 and over: stature and body mass per sex, NHANES 2015-2018.
#
# Source: Fryar CD, Carroll MD, Gu Q, Afful J, Ogden CL (2021). Anthropometric reference data for
# children and adults: United States, 2015-2018. National Center for Health Statistics, Vital and
# Health Statistics, Series 3, No. 46. PMID 33541517.
# https://www.cdc.gov/nchs/data/series/sr_03/sr03-046-508.pdf
# Tables 3 (weight, women), 5 (weight, men), 9 (height, women) and 11 (height, men); all race and
# Hispanic-origin groups, age 20 and over, weighted estimates of the civilian noninstitutionalized
# population; pregnant women are excluded from the weights. Examined: men 5092 (height) and 5085
# (weight), women 5510 (height) and 5386 (weight).
#
# How the figures were read: the report itself could not be fetched here. The means and 5th, 50th and
# 95th percentiles below are an open-source project's transcription of the four tables; independent
# transcriptions in three other projects agree where they overlap (mean height 175.3 cm men and
# 161.3 cm women; women's median weight 73.1 kg and median height 161.3 cm; men's mean weight
# 199.8 lb = 90.6 kg). The report's standard errors were not transcribed and are not used.
#
# Model (src/study/population.h): stature H normal, ln(mass) normal, (H, ln M) bivariate normal.
# - Height: mean_m is the published mean; sd_m = (p95 - p5) / (2 x 1.6449), the spread of the
#   published 5th-95th percentiles.
# - Mass: median_kg and log_sd minimise the summed squares of the model's errors (in kg) at the
#   published 5th, 50th, 95th percentiles and mean together (a grid search, steps 5e-5 in ln kg and
#   2e-4 in log_sd; then rounded to the digits below). A log-normal cannot follow NHANES weight
#   exactly: the published upper half (p50 to p95) is wider in log terms than the lower half, more so
#   for women, and the fit splits the difference.
# - Correlation: Fryar et al. publish no height-weight correlation. The values below are those of
#   ANSUR II (see ansur-ii.yaml: r(H, M) 0.47 men, 0.53 women, as correlations of H and ln M 0.47
#   and 0.54). That is an assumption: soldiers meet height-weight standards, and the general
#   population, with more spread of body fat at a given height, likely has a lower correlation. A
#   study whose answers depend on it should vary it.
#
# How well the model reproduces the published figures (model minus published):
#                   height cm: p5     p50    p95    mean  |  mass kg: p5    p50    p95    mean
#   men   model          163.0  175.3  187.6  175.3        |       60.5   88.6  129.8   91.0
#         error           +0.2   -0.1   +0.2    0.0        |       -1.2   +1.2   -0.5   +0.4
#   women model          150.0  161.3  172.6  161.3        |       47.7   75.2  118.6   78.1
#         error           +0.2    0.0   +0.1    0.0        |       -2.1   +2.1   -1.0   +0.6
# (tests/study/population_loader_test.cpp checks every published percentile to 1.5 cm and 3 kg, and the means.)

name: us-adults-nhanes
format: population
title: US adults aged 20 and over, NHANES 2015-2018 (Fryar et al. 2021)
source: >-
  Fryar CD, Carroll MD, Gu Q, Afful J, Ogden CL (2021). Anthropometric reference data for children and
  adults: United States, 2015-2018. Vital Health Stat 3(46). https://www.cdc.gov/nchs/data/series/sr_03/sr03-046-508.pdf

sexes:
  male:
    height: {mean_m: 1.753, sd_m: 0.0748}
    mass: {median_kg: 88.6, log_sd: 0.232}
    height_log_mass_correlation: 0.47   # borrowed from ANSUR II (see above)
    published:
      tables: Table 11 (height, n = 5092), Table 5 (weight, n = 5085)
      height: {mean_cm: 175.3, p5_cm: 162.8, p50_cm: 175.4, p95_cm: 187.4}
      mass: {mean_kg: 90.6, p5_kg: 61.7, p50_kg: 87.4, p95_kg: 130.3}
  female:
    height: {mean_m: 1.613, sd_m: 0.0690}
    mass: {median_kg: 75.2, log_sd: 0.277}
    height_log_mass_correlation: 0.54   # borrowed from ANSUR II (see above)
    published:
      tables: Table 9 (height, n = 5510), Table 3 (weight, n = 5386, pregnant women excluded)
      height: {mean_cm: 161.3, p5_cm: 149.8, p50_cm: 161.3, p95_cm: 172.5}
      mass: {mean_kg: 77.5, p5_kg: 49.8, p50_kg: 73.1, p95_kg: 119.6}

# The statures the vehicle model supports (src/driver/README.md: every subject from 1.45 to 2.05 m reaches the
# grips). Draws outside are rejected, so the distribution keeps its shape inside: the model puts
# 0.9 % of women and 0.003 % of men below 1.45 m, 0.004 % of men above 2.05 m. Mass is not truncated.
truncation:
  height_m: [1.45, 2.05]
