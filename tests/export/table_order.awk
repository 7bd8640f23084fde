# Puts each state's <transition>s (each after its "row N" comment) back in
# table order: what an export that ignored Boost.MSM's priority would write.
function flush(   i) {
    for (i = n; i >= 1; i--) print pair[i]
    n = 0
}
/<!-- row [0-9]+ of / { comment = $0; next }
/<transition / { pair[++n] = comment "\n" $0; next }
{ flush(); print }
END { flush() }
