control: A[ fuel > 0 U Car.home ]
control: A[ fuel == 2 W Car.ditch ]
control: A[ Car.road U Car.ditch ]
