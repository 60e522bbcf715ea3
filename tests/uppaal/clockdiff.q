control: A<> Game.win
control: A<> Game.win || Game.win2
control: A[] x - y <= 4
