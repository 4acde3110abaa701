#!/usr/bin/awk -f
# Paired comparison of two strategies of a campaign's episodes.csv (the same
# pushes, episode index = case x strategies + strategy):
#
#   awk -v A=ankle+stepping -v B=ankle+stepping-ss -f paired.awk episodes.csv episodes.csv
#
# (the file twice: the first pass counts the strategies). Options:
# -v SECTOR=45 groups continuous directions into sectors of that width
# centred on 0, 45, ... deg; -v PHASE=SS (or DS) keeps only pushes in that
# phase. Per push direction
# and in total: pairs, both recovered, only A, only B, both fell, the rates of
# A and B, their difference A - B with Newcombe's 95 % interval for paired
# proportions (method 10: from the two Wilson intervals and the correlation
# of the pairs), and the exact two-sided McNemar p-value (binomial on the
# discordant pairs). `error` episodes drop their pair.
BEGIN { FS = ","; z = 1.959963984540054 }
FNR == 1 {
  pass++
  for (i = 1; i <= NF; i++) col[$i] = i
  next
}
pass == 1 { if (!($col["strategy"] in seen)) { seen[$col["strategy"]] = 1; k++ } next }
{
  c = int($col["index"] / k)
  s = $col["strategy"]
  if (s != A && s != B) next
  if (PHASE != "" && $col["push.phase"] != PHASE) next
  d = $col["push.direction_deg"] + 0
  if (SECTOR > 0) { d = int((d + SECTOR / 2 + 720) / SECTOR) * SECTOR; d = d % 360 }
  dir[c] = d
  out[c, s] = $col["outcome"]
}
function wilson_low(x, n,   p, m, h) { p = x / n; m = (p + z*z/(2*n)) / (1 + z*z/n); h = z / (1 + z*z/n) * sqrt(p*(1-p)/n + z*z/(4*n*n)); return m - h }
function wilson_high(x, n,  p, m, h) { p = x / n; m = (p + z*z/(2*n)) / (1 + z*z/n); h = z / (1 + z*z/n) * sqrt(p*(1-p)/n + z*z/(4*n*n)); return m + h }
function mcnemar(b, c,   n, k2, i, p, lp) {  # exact two-sided: 2 P(X <= min(b, c)), X ~ Bin(b + c, 1/2)
  n = b + c; if (n == 0) return 1
  k2 = b < c ? b : c; p = 0
  for (i = 0; i <= k2; i++) { lp = lgamma_(n + 1) - lgamma_(i + 1) - lgamma_(n - i + 1) - n * log(2); p += exp(lp) }
  p *= 2; return p > 1 ? 1 : p
}
function lgamma_(x,   r) { r = 0; while (x > 1) { x--; r += log(x) } return r }  # log((x-1)!) for whole x
function row(label, a, b, c, d,   n, p1, p2, l1, u1, l2, u2, den, phi, dl, du, delta) {
  n = a + b + c + d; if (n == 0) return
  p1 = (a + b) / n; p2 = (a + c) / n
  l1 = wilson_low(a + b, n); u1 = wilson_high(a + b, n); l2 = wilson_low(a + c, n); u2 = wilson_high(a + c, n)
  den = (a + b) * (c + d) * (a + c) * (b + d); phi = den > 0 ? (a * d - b * c) / sqrt(den) : 0
  delta = p1 - p2
  dl = sqrt((p1 - l1)^2 - 2 * phi * (p1 - l1) * (u2 - p2) + (u2 - p2)^2)
  du = sqrt((u1 - p1)^2 - 2 * phi * (u1 - p1) * (p2 - l2) + (p2 - l2)^2)
  printf "| %s | %d | %d | %d | %d | %d | %.3f [%.3f, %.3f] | %.3f [%.3f, %.3f] | %+.3f [%+.3f, %+.3f] | %.3g |\n", \
    label, n, a, b, c, d, p1, l1, u1, p2, l2, u2, delta, delta - dl, delta + du, mcnemar(b, c)
}
END {
  printf "| direction | pairs | both recovered | only %s | only %s | both fell | %s | %s | difference | McNemar p |\n", A, B, A, B
  print "|---|---|---|---|---|---|---|---|---|---|"
  for (cc in dir) {
    if (out[cc, A] == "" || out[cc, B] == "" || out[cc, A] == "error" || out[cc, B] == "error") continue
    ra = out[cc, A] == "recovered"; rb = out[cc, B] == "recovered"
    g = dir[cc] + 0; dirs[g] = 1
    t = ra && rb ? 1 : (ra ? 2 : (rb ? 3 : 4))
    cnt[g, t]++; tot[t]++
  }
  m = 0; for (g in dirs) list[++m] = g + 0
  for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (list[j] < list[i]) { t = list[i]; list[i] = list[j]; list[j] = t }
  for (i = 1; i <= m; i++) row(list[i], cnt[list[i], 1] + 0, cnt[list[i], 2] + 0, cnt[list[i], 3] + 0, cnt[list[i], 4] + 0)
  row("all", tot[1] + 0, tot[2] + 0, tot[3] + 0, tot[4] + 0)
}
