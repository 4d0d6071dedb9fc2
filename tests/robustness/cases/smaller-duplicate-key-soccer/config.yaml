environment:
  type: soccer_roles
  games: 2
  games: 3
  team: hand_tuned
