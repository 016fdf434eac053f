# Included by inputs/chute.in (-var extra bench/zscan.inc): one bulk layer (+-0.5 d) per height in
# ${zscan}, each into its own run file ${out}.zK.h5 (K = 1, 2, ...), yy and xx components. Used for
# the z = 0 question of docs/validation.md and the several-layers study of docs/benchmarks.md.
#   -var zscan "10.5 11.0 11.5 12.0" -var zlags "200 600 2000 6000 20000"
variable zlags index "200 600 2000 6000 20000"
variable zz index ${zscan}
variable zk index 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16
label zscan_next
compute zl${zk} flow chute/layer every ${every} lags ${zlags} bulk ${zz} 0.5
compute zc${zk} flow chute/corr zl${zk} dr ${dr} width ${width} method ${method} components yy,xx
fix zh${zk} flow chute/h5 ${every} ${block} ${out}.z${zk}.h5 corr zc${zk} hist 0 1 mode overwrite attr h ${h}
next zz zk
jump SELF zscan_next
