# Drops the target of every self-loop, so the state stays as it is (a
# targetless SCXML transition): what an export that made MSM's external
# self-loops internal would write. On a composite MSM re-enters its initial state.
/<state id="/ { match($0, /id="[^"]*"/); state = substr($0, RSTART + 4, RLENGTH - 5) }
/<transition / && index($0, "target=\"" state "\"") { sub(/ target="[^"]*"/, "") }
{ print }
