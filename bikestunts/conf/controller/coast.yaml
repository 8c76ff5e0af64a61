# No balance control: hold the default pose and coast.
_target_: bikestunts.framework.rider.controllers.Coast
