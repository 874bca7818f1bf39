# US Army personnel, 2012: stature and body mass per sex, ANSUR II.
#
# Source: Gordon CC, Blackwell CL, Bradtmiller B, Parham JL, Barrientos P, Paquette SP, Corner BD,
# Carson JM, Venezia JC, Rockwell BM, Mucher M, Kristensen S (2014). 2012 Anthropometric Survey of
# U.S. Army Personnel: Methods and Summary Statistics. Technical Report NATICK/TR-15/007, U.S. Army
# Natick Soldier Research, Development and Engineering Center, Natick MA (December 2014; DTIC
# ADA611869). Public data release: ANSUR_II_MALE_Public.csv (4082 men) and ANSUR_II_FEMALE_Public.csv
# (1986 women), https://www.openlab.psu.edu/ansur2/ (stature in mm, weight in units of 0.1 kg).
#
# How the figures were obtained: the report's printed tables could not be fetched here. The numbers
# below were computed from the two public data files (by an open-source project that tabulates them:
# stature mean and SD, stature quantiles every 5 %, and the least-squares regression of weight on
# stature with its standard error of estimate), not read from the report:
#   men:   stature 1756.2 +- 68.6 mm, p5 1648, p50 1755, p95 1870 mm;
#          weight = -85.309 kg + 0.097273 kg/mm x stature, SEE 12.56 kg
#   women: stature 1628.5 +- 64.2 mm, p5 1525, p50 1626, p95 1740 mm;
#          weight = -80.886 kg + 0.091278 kg/mm x stature, SEE 9.29 kg
# A least-squares line passes through the means, and the residuals are uncorrelated with stature, so
# these give exactly: mean weight = a + b x mean stature (men 85.5 kg, women 67.8 kg), SD of weight =
# sqrt(b² SD_H² + SEE²) (men 14.2 kg, women 11.0 kg), and r(H, M) = b SD_H / SD_M (men 0.469, women
# 0.534). No weight percentiles were available.
#
# Model (src/study/population.h): stature H normal, ln(mass) normal, (H, ln M) bivariate normal.
# - Height: the sample mean and SD.
# - Mass: the log-normal with the sample's mean and SD: log_sd² = ln(1 + (SD/mean)²), median =
#   mean / exp(log_sd²/2).
# - Correlation of H and ln M: rho = r(H, M) x log_sd / sqrt(exp(log_sd²) - 1), which makes the
#   model's correlation of H and M itself equal r (men 0.472, women 0.537; the factor is 1.007).
#
# How well the model reproduces the figures above (model minus data):
#                   height cm: p5     p50    p95    mean  |  mass kg: mean  SD
#   men   model          164.3  175.6  186.9  175.6        |       85.5   14.2
#         error           -0.5   +0.1   -0.1    0.0        |        0.0    0.0
#   women model          152.3  162.9  173.4  162.9        |       67.8   11.0
#         error           -0.2   +0.3   -0.6    0.0        |        0.0    0.0
# (the model's mass percentiles, for reference: men 64.3 / 84.4 / 110.7 kg, women 51.3 / 66.9 /
# 87.2 kg). Soldiers are a selected population (age 17-58, fitness and height-weight standards):
# lighter and less spread in mass than US adults at large (compare us-adults-nhanes.yaml).

name: ansur-ii
format: population
title: US Army personnel 2012, ANSUR II (Gordon et al. 2014), from the public data
source: >-
  Gordon CC, Blackwell CL, Bradtmiller B, et al. (2014). 2012 Anthropometric Survey of U.S. Army
  Personnel: Methods and Summary Statistics. NATICK/TR-15/007. Data: https://www.openlab.psu.edu/ansur2/

sexes:
  male:
    height: {mean_m: 1.7562, sd_m: 0.0686}
    mass: {median_kg: 84.36, log_sd: 0.1652}
    height_log_mass_correlation: 0.472
    published:
      tables: public data, n = 4082 (stature mean, quantiles; weight mean from the regression)
      height: {mean_cm: 175.62, p5_cm: 164.8, p50_cm: 175.5, p95_cm: 187.0}
      mass: {mean_kg: 85.52}
  female:
    height: {mean_m: 1.6285, sd_m: 0.0642}
    mass: {median_kg: 66.89, log_sd: 0.1610}
    height_log_mass_correlation: 0.537
    published:
      tables: public data, n = 1986 (stature mean, quantiles; weight mean from the regression)
      height: {mean_cm: 162.85, p5_cm: 152.5, p50_cm: 162.6, p95_cm: 174.0}
      mass: {mean_kg: 67.76}

# The statures the vehicle model supports (src/driver/README.md: every subject from 1.45 to 2.05 m reaches the
# grips). Draws outside are rejected; the distribution keeps its shape inside: the model puts 0.27 %
# of women and 0.0004 % of men below 1.45 m, 0.001 % of men above 2.05 m. Mass is not truncated.
truncation:
  height_m: [1.45, 2.05]
