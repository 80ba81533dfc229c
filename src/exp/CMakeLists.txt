# exp
