# Where the user is, by scene (the semantic map's `scene`): what "me", "bring me" and "my desk"
# mean there. The model is told it with the map (data/prompts/map.yaml `user_at`); the offline
# step writer delivers there.
household_service: desk_top
